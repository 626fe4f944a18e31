// The two-node geometrically exact (Simo-Reissner) planar beam element with one-point integration:
// strains, internal forces and the consistent tangent, as small free functions on plain values.
#pragma once

#include <Eigen/Core>

#include "core/types.hpp"

namespace bfsi::structure {

/// Section stiffnesses at the element's midpoint.
struct BeamSection {
  double EA = 0.0;  ///< axial (N)
  double GA = 0.0;  ///< shear, kappa G A (N)
  double EI = 0.0;  ///< bending (N m^2)
};

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix36 = Eigen::Matrix<double, 3, 6>;

/// Element state and its derivatives. Degrees of freedom (x_a, y_a, theta_a, x_b, y_b, theta_b).
/// At the midpoint, with r' = (r_b - r_a)/h, theta_m = (theta_a + theta_b)/2, t = (cos, sin)(theta_m)
/// and n = k x t:  axial strain e = r'.t - 1, shear strain g = r'.n, curvature k = (theta_b - theta_a)/h;
/// energy h (EA e^2 + GA g^2 + EI k^2)/2 (Simo & Vu-Quoc 1986, planar case; reduced integration
/// removes shear locking of the linear interpolation).
struct ReissnerElement {
  Vector3 strain = Vector3::Zero();     ///< (e, g, k)
  Vector3 stress = Vector3::Zero();     ///< (N, V, M) = (EA e, GA g, EI k)
  Matrix36 B = Matrix36::Zero();        ///< d strain / d dofs
  Vector6 force = Vector6::Zero();      ///< internal force h B^T stress
  Matrix6 stiffness = Matrix6::Zero();  ///< material + geometric tangent (symmetric)
  double energy = 0.0;                  ///< strain energy (J)
};

/// Evaluates the element of reference length h at the given nodal values. With `tangent` false only
/// strains, stresses, B, force and energy are computed.
ReissnerElement reissner_element(const Vector2& ra, double theta_a, const Vector2& rb, double theta_b, double h,
                                 const BeamSection& section, bool tangent = true);

}  // namespace bfsi::structure
