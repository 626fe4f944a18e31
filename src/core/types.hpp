// The shared numerical vocabulary: Eigen aliases used across bfsi.
#pragma once

#include <Eigen/Core>

namespace bfsi {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Matrix2 = Eigen::Matrix2d;
using Matrix3 = Eigen::Matrix3d;

}  // namespace bfsi
