#include "meshspline/clough_tocher_interpolant.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <string>

#include "clough_tocher/cubic_triangle.hpp"
#include "clough_tocher/index_blocks.hpp"
#include "clough_tocher/thin_plate_energy.hpp"
#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

double along(const Eigen::Vector3d& gradient, const Eigen::Vector3d& r) {
  return gradient.dot(r);
}
Eigen::Vector3d along(const Eigen::Matrix3d& jacobian, const Eigen::Vector3d& r) {
  return jacobian * r;
}

bool finite(double x) {
  return std::isfinite(x);
}
template <class Derived>
bool finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

// sum_i d_i grad(lambda_i): the derivative in the piece's plane.
Gradient<double> chain(const std::array<double, 3>& d, const std::array<Eigen::Vector3d, 3>& g) {
  return d[0] * g[0] + d[1] * g[1] + d[2] * g[2];
}
Gradient<Eigen::Vector3d> chain(const std::array<Eigen::Vector3d, 3>& d,
                                const std::array<Eigen::Vector3d, 3>& g) {
  return d[0] * g[0].transpose() + d[1] * g[1].transpose() + d[2] * g[2].transpose();
}

// What is wrong with triangle t (vertices v), if anything: an index out of range, a repeated
// vertex or zero area.
std::optional<std::string> triangle_problem(const std::vector<Eigen::Vector3d>& sites,
                                            const Triangle& v, std::size_t t) {
  for (int k = 0; k < 3; ++k)
    if (v[k] < 0 || static_cast<std::size_t>(v[k]) >= sites.size())
      return "triangle " + std::to_string(t) + ": vertex index " + std::to_string(v[k]) +
             " is out of range (there are " + std::to_string(sites.size()) + " sites)";
  if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
    return "triangle " + std::to_string(t) + " repeats a vertex";
  const Eigen::Vector3d e1 = sites[v[1]] - sites[v[0]], e2 = sites[v[2]] - sites[v[0]];
  if (e1.cross(e2).norm() <= 1e-14 * e1.norm() * e2.norm())
    return "triangle " + std::to_string(t) + " (vertices " + std::to_string(v[0]) + ", " +
           std::to_string(v[1]) + ", " + std::to_string(v[2]) + ") has zero area";
  return std::nullopt;
}

}  // namespace

template <class T>
CloughTocherNet<T> triangle_net(const std::array<Eigen::Vector3d, 3>& corners,
                                const std::array<T, 3>& values,
                                const std::array<Gradient<T>, 3>& gradients) {
  std::array<std::array<T, 3>, 3> derivative;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) derivative[i][j] = along(gradients[i], corners[j] - corners[i]);
  return clough_tocher_net(corners, values, derivative);
}

PieceCoordinates piece_coordinates(const Eigen::Vector3d& beta) {
  int lowest = 0;
  for (int i = 1; i < 3; ++i)
    if (beta[i] < beta[lowest]) lowest = i;
  const int piece = (lowest + 1) % 3;
  const double m = beta[lowest];
  return {piece, Eigen::Vector3d(3.0 * m, beta[piece] - m, beta[(piece + 1) % 3] - m)};
}

template <class T>
CloughTocherInterpolant<T>::CloughTocherInterpolant(std::vector<Eigen::Vector3d> sites,
                                                    std::vector<T> values,
                                                    std::vector<Gradient<T>> gradients,
                                                    std::vector<Triangle> triangles)
    : sites_(std::move(sites)),
      values_(std::move(values)),
      gradients_(std::move(gradients)),
      triangles_(std::move(triangles)) {
  if (values_.size() != sites_.size() || gradients_.size() != sites_.size())
    throw InputError("Clough-Tocher interpolant: " + std::to_string(sites_.size()) + " sites but " +
                     std::to_string(values_.size()) + " values and " +
                     std::to_string(gradients_.size()) + " gradients");
  for (std::size_t i = 0; i < sites_.size(); ++i)
    if (!finite(sites_[i]) || !finite(values_[i]) || !finite(gradients_[i]))
      throw InputError("Clough-Tocher interpolant: site " + std::to_string(i) +
                       " has a position, value or gradient that is not a finite number");
  // Each triangle checked and its net computed on the threads; the first bad one (in
  // triangle order) reported afterwards, so the message does not depend on the threads.
  std::vector<char> rejected(triangles_.size(), 0);
  nets_.resize(triangles_.size());
  for_each_block(triangles_.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      const Triangle& v = triangles_[t];
      if (triangle_problem(sites_, v, t)) {
        rejected[t] = 1;
        continue;
      }
      nets_[t] = triangle_net<T>(corners(t), {values_[v[0]], values_[v[1]], values_[v[2]]},
                                 {gradients_[v[0]], gradients_[v[1]], gradients_[v[2]]});
    }
  });
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    if (rejected[t]) throw InputError(*triangle_problem(sites_, triangles_[t], t));
}

template <class T>
std::array<Eigen::Vector3d, 3> CloughTocherInterpolant<T>::corners(std::size_t t) const {
  const Triangle& v = triangles_[t];
  return {sites_[v[0]], sites_[v[1]], sites_[v[2]]};
}

template <class T>
T CloughTocherInterpolant<T>::value(std::size_t t, const Eigen::Vector3d& barycentric) const {
  const PieceCoordinates pc = piece_coordinates(barycentric);
  return evaluate_cubic(piece_net(nets_[t], pc.piece), pc.barycentric).value;
}

template <class T>
Gradient<T> CloughTocherInterpolant<T>::gradient(std::size_t t,
                                                 const Eigen::Vector3d& barycentric) const {
  const PieceCoordinates pc = piece_coordinates(barycentric);
  const CubicJet<T> jet = evaluate_cubic(piece_net(nets_[t], pc.piece), pc.barycentric);
  return chain(jet.d, barycentric_gradients(sub_triangle(corners(t), pc.piece)));
}

template <class T>
double CloughTocherInterpolant<T>::energy(std::size_t t) const {
  const std::array<Eigen::Vector3d, 3> p = corners(t);
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) sum += thin_plate_energy(sub_triangle(p, k), piece_net(nets_[t], k));
  return sum;
}

// The triangles' energies in parallel, summed in triangle order: the same sum on any number
// of threads.
template <class T>
double CloughTocherInterpolant<T>::energy() const {
  std::vector<double> energies(triangles_.size());
  for_each_block(triangles_.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) energies[t] = energy(t);
  });
  double sum = 0.0;
  for (double e : energies) sum += e;
  return sum;
}

template class CloughTocherInterpolant<double>;
template class CloughTocherInterpolant<Eigen::Vector3d>;
template CloughTocherNet<double> triangle_net(const std::array<Eigen::Vector3d, 3>&,
                                              const std::array<double, 3>&,
                                              const std::array<Gradient<double>, 3>&);
template CloughTocherNet<Eigen::Vector3d> triangle_net(
    const std::array<Eigen::Vector3d, 3>&, const std::array<Eigen::Vector3d, 3>&,
    const std::array<Gradient<Eigen::Vector3d>, 3>&);

}  // namespace meshspline::clough_tocher
