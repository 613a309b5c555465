#include "coons/g2_vertex_condition.hpp"

#include <Eigen/QR>

namespace meshspline::coons {
namespace {

Eigen::VectorXd consistent_projection(const VertexJets& jets) {
  const Eigen::MatrixXd basis = g2_consistent_basis(jets);
  return basis * basis.colPivHouseholderQr().solve(normal_components(jets));
}

}  // namespace

Eigen::VectorXd normal_components(const VertexJets& jets) {
  const int n = jets.valence();
  Eigen::VectorXd x(2 * n);
  for (int i = 0; i < n; ++i) {
    x[2 * i] = jets.second_derivatives[i].dot(jets.normal);
    x[2 * i + 1] = jets.twists[i].dot(jets.normal);
  }
  return x;
}

Eigen::MatrixXd g2_consistent_basis(const VertexJets& jets) {
  const int n = jets.valence();
  const Eigen::Matrix<double, 3, 2> plane = tangent_plane_basis(jets.normal, jets.tangents[0]);
  Eigen::MatrixXd basis(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = plane.transpose() * jets.tangents[i];
    const Eigen::Vector2d b = plane.transpose() * jets.tangents[(i + 1) % n];
    basis.row(2 * i) << a.x() * a.x(), 2.0 * a.x() * a.y(), a.y() * a.y();
    basis.row(2 * i + 1) << a.x() * b.x(), a.x() * b.y() + a.y() * b.x(), a.y() * b.y();
  }
  return basis;
}

Eigen::Vector3d second_fundamental_form(const VertexJets& jets) {
  return g2_consistent_basis(jets).colPivHouseholderQr().solve(normal_components(jets));
}

double g2_vertex_residual(const VertexJets& jets) {
  return (normal_components(jets) - consistent_projection(jets)).lpNorm<Eigen::Infinity>();
}

VertexJets adjust_to_g2(VertexJets jets) {
  const Eigen::VectorXd delta = consistent_projection(jets) - normal_components(jets);
  for (int i = 0; i < jets.valence(); ++i) {
    jets.second_derivatives[i] += delta[2 * i] * jets.normal;
    jets.twists[i] += delta[2 * i + 1] * jets.normal;
  }
  return jets;
}

}  // namespace meshspline::coons
