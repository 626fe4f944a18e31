// Small plane-geometry helpers shared by the strip, body, coupling and scenario code.
#pragma once

#include "core/types.hpp"

namespace bfsi::core {

/// z component of the cross product of two plane vectors, a_x b_y - a_y b_x: the moment of a force
/// b applied at arm a.
inline double cross2(const Vector2& a, const Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The vector turned a quarter turn counter-clockwise, (-u_y, u_x): e_z x u.
inline Vector2 perp(const Vector2& u) {
  return Vector2(-u.y(), u.x());
}

}  // namespace bfsi::core
