#include "biquartic/curve_net.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>

#include "meshspline/error.hpp"

namespace meshspline::biquartic {
namespace {

constexpr int kEnclosureSweeps = 200;
constexpr double kEnclosureTolerance = 1e-15;
constexpr double kEnclosureStep = 1.25;
constexpr double kEnclosureRange = 3.0;

bool starts_at_tail(HalfedgeId h) {
  return h.value % 2 == 0;
}

HermiteCurve leaving_curve(const std::vector<HermiteCurve>& curves, HalfedgeId h) {
  const HermiteCurve& c = curves[h.value / 2];
  return starts_at_tail(h) ? c : reversed(c);
}

// The patch corners at v as pairs of positions in out = mesh.outgoing(v).
std::vector<std::pair<int, int>> corner_pairs(const PolyMesh& mesh,
                                              const std::vector<HalfedgeId>& out) {
  const int k = static_cast<int>(out.size());
  std::vector<std::pair<int, int>> corners;
  for (int i = 0; i < k; ++i)
    if (!mesh.is_boundary(out[i])) corners.emplace_back(i, (i + 1) % k);
  return corners;
}

// The vertex enclosure constraint at an interior vertex with an even number k of edges.
// With t_i the tangents leaving v, theta_c the angle of corner c = (a, b) and the normal
// curvatures kappa_i = n . X_i''(0) / |t_i|^2, the corner conditions (make_vertex_consistent)
// read sin theta_c (G_a + G_b) = cos theta_c (kappa_a - kappa_b); their alternating sum
//   sum_c (-1)^c cot theta_c (kappa_a - kappa_b) = 0
// is needed for a solution. kappa_i = A_i u_i with u_i = 1 / |t_i|^2 and A_i = n . X_i''(0)
// independent of |t_i| (n . t_i = 0), so the constraint is linear in u: one step changes
// the u_i of v the least (relative to u_i) that meets it. A change at v moves A at the far
// ends, so the sweep over all vertices repeats. Returns |constraint| * mean edge length
// before the step (0 where the constraint does not apply).
double enforce_vertex_enclosure(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                                VertexId v, std::vector<HermiteCurve>& curves) {
  const std::vector<HalfedgeId> out = mesh.outgoing(v);
  const int k = static_cast<int>(out.size());
  if (mesh.is_boundary(v) || k % 2 != 0) return 0;
  const Eigen::Vector3d& n = normals[v.index()];
  Eigen::VectorXd a(k), u(k), gradient = Eigen::VectorXd::Zero(k);
  std::vector<Eigen::Vector3d> t(k);
  double length = 0;
  for (int i = 0; i < k; ++i) {
    const HermiteCurve c = leaving_curve(curves, out[i]);
    t[i] = c.t0.normalized();
    a(i) = n.dot(c.derivative(0, 2));
    u(i) = 1 / c.t0.squaredNorm();
    length += (c.p1 - c.p0).norm() / k;
  }
  double constraint = 0;
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    const double cot = t[i].dot(t[j]) / n.cross(t[i]).dot(t[j]);
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    constraint += sign * cot * (a(i) * u(i) - a(j) * u(j));
    gradient(i) += sign * cot * a(i);
    gradient(j) -= sign * cot * a(j);
  }
  const Eigen::VectorXd weighted = u.cwiseProduct(u).cwiseProduct(gradient);
  const double denominator = weighted.dot(gradient);
  const double measure = std::abs(constraint) * length;
  if (!(denominator > 0)) return measure;
  const Eigen::VectorXd u_new = u - (constraint / denominator) * weighted;
  if ((u_new.array() <= 0).any()) return measure;
  // A step changes no magnitude by more than kEnclosureStep and none leaves
  // [1/kEnclosureRange, kEnclosureRange] times the chord (the Eq. 4.58 magnitude).
  for (int i = 0; i < k; ++i) {
    HermiteCurve& c = curves[out[i].value / 2];
    Eigen::Vector3d& tangent = starts_at_tail(out[i]) ? c.t0 : c.t1;
    const double chord = (c.p1 - c.p0).norm();
    const double factor =
        std::clamp(std::sqrt(u(i) / u_new(i)), 1 / kEnclosureStep, kEnclosureStep);
    const double magnitude =
        std::clamp(factor * tangent.norm(), chord / kEnclosureRange, chord * kEnclosureRange);
    tangent *= magnitude / tangent.norm();
  }
  return measure;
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
  const std::vector<std::pair<int, int>> corners = corner_pairs(mesh, out);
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
  std::vector<HermiteCurve> curves(mesh.num_edges());
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const VertexId a = mesh.tail(h);
    const VertexId b = mesh.head(h);
    curves[e] = edge_curve(mesh.position(a), vertex_normals[a.index()], mesh.position(b),
                           vertex_normals[b.index()]);
    if (curves[e].t0.isZero() || curves[e].t1.isZero())
      throw InputError("edge " + std::to_string(e) + " (vertices " + std::to_string(a.index()) +
                       " and " + std::to_string(b.index()) +
                       ", counted from 0) is parallel to the normal at vertex " +
                       std::to_string(curves[e].t0.isZero() ? a.index() : b.index()) +
                       ": no tangent orthogonal to that normal points along it");
  }
  for (int sweep = 0; sweep < kEnclosureSweeps; ++sweep) {
    double worst = 0;
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
      worst = std::max(worst, enforce_vertex_enclosure(mesh, vertex_normals, VertexId(v), curves));
    net.enclosure_sweeps = sweep + 1;
    if (worst <= kEnclosureTolerance) break;
  }
  net.edges.resize(mesh.num_edges());
  std::vector<EndCrossSlopes> slopes(mesh.num_edges());
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const Eigen::Vector3d& na = vertex_normals[mesh.tail(h).index()];
    const Eigen::Vector3d& nb = vertex_normals[mesh.head(h).index()];
    const CubicNormalFit fit = minimal_cubic_normal(curves[e], na, nb);
    net.edges[e] = {curves[e], fit.normal};
    slopes[e] = end_cross_slopes(curves[e], fit.normal);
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
