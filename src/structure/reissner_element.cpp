// Planar Simo-Reissner beam element: strains, forces and tangent (one Gauss point).
#include "structure/reissner_element.hpp"

#include <cmath>

namespace bfsi::structure {

ReissnerElement reissner_element(const Vector2& ra, double theta_a, const Vector2& rb, double theta_b, double h,
                                 const BeamSection& section, bool tangent) {
  ReissnerElement out;
  const Vector2 dr = (rb - ra) / h;
  const double theta = 0.5 * (theta_a + theta_b);
  const Vector2 t(std::cos(theta), std::sin(theta));
  const Vector2 n(-t.y(), t.x());
  const double stretch = dr.dot(t);  // 1 + e
  const double shear = dr.dot(n);
  out.strain = Vector3(stretch - 1.0, shear, (theta_b - theta_a) / h);
  out.stress = Vector3(section.EA * out.strain[0], section.GA * out.strain[1], section.EI * out.strain[2]);
  out.energy = 0.5 * h * (out.stress.dot(out.strain));

  // d r'/d dofs (2 x 6) and d theta_m/d dofs (1 x 6).
  Eigen::Matrix<double, 2, 6> Dr = Eigen::Matrix<double, 2, 6>::Zero();
  Dr(0, 0) = -1.0 / h;
  Dr(1, 1) = -1.0 / h;
  Dr(0, 3) = 1.0 / h;
  Dr(1, 4) = 1.0 / h;
  Eigen::Matrix<double, 1, 6> Dt = Eigen::Matrix<double, 1, 6>::Zero();
  Dt(0, 2) = 0.5;
  Dt(0, 5) = 0.5;
  // de = t.dr' + g dtheta_m;  dg = n.dr' - (1 + e) dtheta_m;  dk = (dtheta_b - dtheta_a)/h.
  out.B.row(0) = t.transpose() * Dr + shear * Dt;
  out.B.row(1) = n.transpose() * Dr - stretch * Dt;
  out.B(2, 2) = -1.0 / h;
  out.B(2, 5) = 1.0 / h;
  out.force = h * out.B.transpose() * out.stress;
  if (!tangent) return out;

  const Eigen::Matrix3d D = Vector3(section.EA, section.GA, section.EI).asDiagonal();
  // Second derivatives: e_qq = Dr^T n Dt + Dt^T n^T Dr - (1 + e) Dt^T Dt,
  //                     g_qq = -Dr^T t Dt - Dt^T t^T Dr - g Dt^T Dt.
  const Eigen::Matrix<double, 6, 1> rn = Dr.transpose() * n, rt = Dr.transpose() * t;
  const Matrix6 e_qq = rn * Dt + Dt.transpose() * rn.transpose() - stretch * Dt.transpose() * Dt;
  const Matrix6 g_qq = -rt * Dt - Dt.transpose() * rt.transpose() - shear * Dt.transpose() * Dt;
  out.stiffness = h * (out.B.transpose() * D * out.B + out.stress[0] * e_qq + out.stress[1] * g_qq);
  return out;
}

}  // namespace bfsi::structure
