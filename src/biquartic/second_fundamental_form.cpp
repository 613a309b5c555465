#include "biquartic/second_fundamental_form.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <vector>

namespace meshspline::biquartic {

double SecondFundamentalForm::operator()(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const double ax = a.dot(e1), ay = a.dot(e2), bx = b.dot(e1), by = b.dot(e2);
  return coefficients(0) * ax * bx + coefficients(1) * (ax * by + ay * bx) +
         coefficients(2) * ay * by;
}

Eigen::Vector3d SecondFundamentalForm::coefficient_gradient(const Eigen::Vector3d& a) const {
  const double x = a.dot(e1), y = a.dot(e2);
  return {x * x, 2 * x * y, y * y};
}

SecondFundamentalForm fit_second_fundamental_form(const PolyMesh& mesh,
                                                  std::span<const Eigen::Vector3d> normals,
                                                  VertexId v) {
  const Eigen::Vector3d& n = normals[v.index()];
  SecondFundamentalForm form;
  form.e1 = n.unitOrthogonal();
  form.e2 = n.cross(form.e1);
  form.coefficients.setZero();
  std::vector<Eigen::RowVector3d> rows;
  std::vector<double> rhs;
  for (const HalfedgeId h : mesh.outgoing(v)) {
    const VertexId q = mesh.head(h);
    const Eigen::Vector3d d = mesh.position(q) - mesh.position(v);
    const double x = d.dot(form.e1), y = d.dot(form.e2);
    const double planar = x * x + y * y;
    if (!(planar > 0)) continue;
    // the circle through q tangent to the plane at v: II(u, u) = 2 n . d / |d|^2 along u
    rows.emplace_back(x * x / planar, 2 * x * y / planar, y * y / planar);
    rhs.push_back(2 * d.dot(n) / d.squaredNorm());
    // the change of normal along the chord: S (x, y) = -(n_q - n) in the frame, per |d|
    const Eigen::Vector3d change = normals[q.index()] - n;
    const double length = d.norm();
    rows.emplace_back(x / length, y / length, 0);
    rhs.push_back(-change.dot(form.e1) / length);
    rows.emplace_back(0, x / length, y / length);
    rhs.push_back(-change.dot(form.e2) / length);
  }
  // No neighbour off the vertex in the tangent plane: nothing to fit.
  if (rows.empty()) return form;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::VectorXd b(a.rows());
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    a.row(r) = rows[r];
    b(r) = rhs[r];
  }
  form.coefficients = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(a).solve(b);
  return form;
}

}  // namespace meshspline::biquartic
