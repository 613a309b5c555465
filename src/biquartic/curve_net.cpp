#include "biquartic/curve_net.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <string>

#include "meshspline/error.hpp"

namespace meshspline::biquartic {
namespace {

bool starts_at_tail(HalfedgeId h) {
  return h.value % 2 == 0;
}

// Where one edge leaves a vertex: its tangent, K = n . X''(0) and cross direction n x t/|t|.
struct Leaving {
  Eigen::Vector3d tangent;
  double curvature;
  Eigen::Vector3d cross;
};

Leaving leaving(const EdgeNet& edge) {
  const Eigen::Vector3d t = edge.curve.derivative(0, 1);
  return {t, edge.normal.n0.dot(edge.curve.derivative(0, 2)), edge.normal.n0.cross(t.normalized())};
}

double& slope_at(std::vector<EndCrossSlopes>& slopes, HalfedgeId h) {
  EndCrossSlopes& s = slopes[h.value / 2];
  return starts_at_tail(h) ? s.start : s.end;
}

// Moves the end cross slopes of the edges at v the least that makes every patch corner at v
// consistent; returns the remaining largest corner residual.
double make_vertex_consistent(const PolyMesh& mesh, const CurveNet& net, VertexId v,
                              std::vector<EndCrossSlopes>& slopes) {
  const std::vector<HalfedgeId> out = mesh.outgoing(v);
  const int k = static_cast<int>(out.size());
  std::vector<Leaving> edges;
  for (const HalfedgeId h : out) edges.push_back(leaving(oriented(net, mesh, h)));
  std::vector<std::pair<int, int>> corners;
  for (int i = 0; i < k; ++i)
    if (!mesh.is_boundary(out[i])) corners.emplace_back(i, (i + 1) % k);
  if (corners.empty()) return 0;
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(corners.size()), k);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(corners.size()));
  Eigen::VectorXd g(k);
  for (int i = 0; i < k; ++i) g(i) = slope_at(slopes, out[i]);
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const auto [i, j] = corners[c];
    const Leaving& a = edges[i];
    const Leaving& b = edges[j];
    const double la = a.tangent.norm();
    const double lb = b.tangent.norm();
    // G_a m_a . t_b - G_b m_b . t_a = K_a t_a . t_b / |t_a|^2 - K_b t_a . t_b / |t_b|^2
    const Eigen::Index r = static_cast<Eigen::Index>(c);
    rows(r, i) += a.cross.dot(b.tangent) / (la * lb);
    rows(r, j) -= b.cross.dot(a.tangent) / (la * lb);
    rhs(r) =
        a.tangent.dot(b.tangent) / (la * lb) * (a.curvature / (la * la) - b.curvature / (lb * lb));
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(rows);
  g += cod.solve(rhs - rows * g);
  for (int i = 0; i < k; ++i) slope_at(slopes, out[i]) = g(i);
  return (rows * g - rhs).cwiseAbs().maxCoeff();
}

}  // namespace

EdgeNet oriented(const CurveNet& net, const PolyMesh& mesh, HalfedgeId h) {
  const EdgeNet& e = net.edges[mesh.edge(h).index()];
  if (starts_at_tail(h)) return e;
  return {reversed(e.curve), reversed(e.normal)};
}

CurveNet build_curve_net(const PolyMesh& mesh, std::span<const Eigen::Vector3d> vertex_normals) {
  CurveNet net;
  net.edges.resize(mesh.num_edges());
  std::vector<EndCrossSlopes> slopes(mesh.num_edges());
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const VertexId a = mesh.tail(h);
    const VertexId b = mesh.head(h);
    const Eigen::Vector3d& na = vertex_normals[a.index()];
    const Eigen::Vector3d& nb = vertex_normals[b.index()];
    const HermiteCurve curve = edge_curve(mesh.position(a), na, mesh.position(b), nb);
    if (curve.t0.isZero() || curve.t1.isZero())
      throw InputError("edge " + std::to_string(e) + " (vertices " + std::to_string(a.index()) +
                       " and " + std::to_string(b.index()) +
                       ", counted from 0) is parallel to "
                       "the normal at vertex " +
                       std::to_string(curve.t0.isZero() ? a.index() : b.index()) +
                       ": no tangent orthogonal to that normal points along it");
    const CubicNormalFit fit = minimal_cubic_normal(curve, na, nb);
    net.edges[e] = {curve, fit.normal};
    slopes[e] = end_cross_slopes(curve, fit.normal);
  }
  net.vertex_residual.resize(mesh.num_vertices());
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    net.vertex_residual[v] = make_vertex_consistent(mesh, net, VertexId(v), slopes);
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    EdgeNet& edge = net.edges[e];
    const CubicNormalFit fit =
        cubic_normal_with_cross_slopes(edge.curve, edge.normal.n0, edge.normal.n1, slopes[e]);
    edge.normal = fit.normal;
    net.max_orthogonality_residual = std::max(net.max_orthogonality_residual, fit.residual);
  }
  return net;
}

}  // namespace meshspline::biquartic
