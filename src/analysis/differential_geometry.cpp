#include "meshspline/differential_geometry.hpp"

#include <Eigen/Dense>

namespace meshspline {

SurfaceJet surface_jet(const BSplineSurface& surface, double u, double v, KnotSide side_u,
                       KnotSide side_v) {
  const SurfacePartials d = surface.derivatives(u, v, 2, 2, side_u, side_v);
  return {d(0, 0), d(1, 0), d(0, 1), d(2, 0), d(1, 1), d(0, 2)};
}

std::optional<FundamentalForms> fundamental_forms(const SurfaceJet& jet) {
  const std::optional<Eigen::Vector3d> n = unit_normal(jet);
  if (!n) return std::nullopt;
  FundamentalForms forms;
  forms.first << jet.su.dot(jet.su), jet.su.dot(jet.sv), jet.su.dot(jet.sv), jet.sv.dot(jet.sv);
  forms.second << jet.suu.dot(*n), jet.suv.dot(*n), jet.suv.dot(*n), jet.svv.dot(*n);
  return forms;
}

Eigen::Matrix2d shape_operator(const FundamentalForms& forms) {
  return forms.first.inverse() * forms.second;
}

std::optional<Eigen::Matrix2d> shape_operator_in_basis(const SurfaceJet& jet,
                                                       const Eigen::Vector3d& e1,
                                                       const Eigen::Vector3d& e2,
                                                       double normal_sign) {
  const std::optional<FundamentalForms> forms = fundamental_forms(jet);
  if (!forms) return std::nullopt;
  Eigen::Matrix<double, 3, 2> frame;
  frame << e1, e2;
  Eigen::Matrix<double, 3, 2> jacobian;
  jacobian << jet.su, jet.sv;
  // Basis coordinates c -> parameter coordinates I^-1 J^T E c -> S -> basis coordinates.
  const Eigen::Matrix2d to_basis = frame.transpose() * jacobian;
  const Eigen::Matrix2d first_inverse = forms->first.inverse();
  const Eigen::Matrix2d s =
      normal_sign * to_basis * first_inverse * forms->second * first_inverse * to_basis.transpose();
  return Eigen::Matrix2d(0.5 * (s + s.transpose()));
}

double gaussian_curvature(const FundamentalForms& forms) {
  return forms.second.determinant() / forms.first.determinant();
}

double mean_curvature(const FundamentalForms& forms) {
  return 0.5 * shape_operator(forms).trace();
}

std::optional<PrincipalCurvatures> principal_curvatures(const SurfaceJet& jet) {
  const std::optional<Eigen::Vector3d> n = unit_normal(jet);
  if (!n) return std::nullopt;
  const Eigen::Vector3d e1 = jet.su.normalized();
  const Eigen::Vector3d e2 = n->cross(e1);
  const Eigen::Matrix2d s = *shape_operator_in_basis(jet, e1, e2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(s);
  PrincipalCurvatures result;
  result.k1 = eigen.eigenvalues()(1);
  result.k2 = eigen.eigenvalues()(0);
  result.d1 = (e1 * eigen.eigenvectors()(0, 1) + e2 * eigen.eigenvectors()(1, 1)).normalized();
  result.d2 = (e1 * eigen.eigenvectors()(0, 0) + e2 * eigen.eigenvectors()(1, 0)).normalized();
  return result;
}

}  // namespace meshspline
