#include "biquartic/curve_net.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "base/parallel_for_lowest_error.hpp"
#include "biquartic/second_fundamental_form.hpp"
#include "meshspline/error.hpp"

namespace meshspline::biquartic {
namespace {

// above the rounding floor of the constraints (Gauss-Newton stalled at 2.8e-14 on a torus)
constexpr double kEnclosureTolerance = 1e-12;
constexpr double kEnclosureStep = 1.25;
constexpr int kEnclosureSteps = 100;
constexpr double kLeastCost = 1e-12;  // slope costs below count as this (weights stay finite)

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

// The tangent of h's edge at tail(h).
Eigen::Vector3d& tangent_at_tail(std::vector<HermiteCurve>& curves, HalfedgeId h) {
  HermiteCurve& c = curves[h.value / 2];
  return starts_at_tail(h) ? c.t0 : c.t1;
}

// The vertex enclosure constraint at an interior vertex v with an even number k of edges.
// With t_i the unit tangents leaving v, theta_c the angle of corner c = (i, i + 1) and the
// normal curvatures kappa_i = A_i / s_i^2 (A_i = n . X_i''(0), s_i = |X_i'(0)|), the corner
// conditions (make_vertex_consistent) read sin theta_c (G_i + G_i+1) = cos theta_c
// (kappa_i - kappa_i+1); their alternating sum
//   c_v = sum_c (-1)^c cot theta_c (kappa_i - kappa_i+1) = sum_i w_i A_i / s_i^2 = 0
// is needed for a solution (times the mean chord at v, to make it dimensionless). With
// A_i = 6 n . d_i + 2 s_far n . t_far (t_far: unit tangent leaving the far end),
// dc_v/ds_i = -2 w_i A_i / s_i^3 and dc_v/ds_far = 2 w_i n . t_far / s_i^2: added as row r of
// the Jacobian with respect to the magnitudes s (per halfedge, at its tail) when entries is
// given.
double enclosure_constraint(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                            const std::vector<HermiteCurve>& curves, VertexId v,
                            const Eigen::VectorXd& s, Eigen::Index r = 0,
                            std::vector<Eigen::Triplet<double>>* entries = nullptr) {
  const Eigen::Vector3d& n = normals[v.index()];
  const std::vector<HalfedgeId> out = mesh.outgoing(v);
  const int k = static_cast<int>(out.size());
  std::vector<Eigen::Vector3d> t(k);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(k);
  double length = 0;
  for (int i = 0; i < k; ++i) {
    const HermiteCurve lc = leaving_curve(curves, out[i]);
    t[i] = lc.t0.normalized();
    length += (lc.p1 - lc.p0).norm() / k;
  }
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    const double cot = t[i].dot(t[j]) / n.cross(t[i]).dot(t[j]);
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    w(i) += sign * cot;
    w(j) -= sign * cot;
  }
  double c = 0;
  for (int i = 0; i < k; ++i) {
    const HermiteCurve lc = leaving_curve(curves, out[i]);
    const double a = n.dot(lc.derivative(0, 2));
    const double si = s(out[i].value);
    const Eigen::Vector3d far = (-lc.t1).normalized();
    c += length * w(i) * a / (si * si);
    if (!entries) continue;
    entries->emplace_back(r, out[i].value, -2 * length * w(i) * a / (si * si * si));
    entries->emplace_back(r, out[i].value ^ 1, 2 * length * w(i) * n.dot(far) / (si * si));
  }
  return c;
}

// The tangent magnitude at tail(h), per halfedge h.
Eigen::VectorXd tangent_magnitudes(std::vector<HermiteCurve>& curves) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(2 * curves.size()));
  for (Eigen::Index h = 0; h < s.size(); ++h)
    s(h) = tangent_at_tail(curves, HalfedgeId(static_cast<std::int32_t>(h))).norm();
  return s;
}

// At an interior vertex of valence 4, c_v = cot theta_0 (kappa_0 - kappa_1) - cot theta_1
// (kappa_1 - kappa_2) + ...; when opposite tangents are collinear, theta_0 + theta_1 = pi and
// the sum telescopes to 0 whatever the curvatures. So where c_v != 0, each opposite pair
// (i, i + 2) of Eq. 4.58 directions u_i is turned in the tangent plane to +-[[u_i - u_i+2]]
// (each by half the pair's departure from collinear), unless that would change the cyclic
// order of the four. Returns the number of vertices changed.
int make_opposite_tangents_collinear(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                                     std::vector<HermiteCurve>& curves) {
  const Eigen::VectorXd s = tangent_magnitudes(curves);
  int count = 0;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_boundary(VertexId(v)) || mesh.valence(VertexId(v)) != 4) continue;
    if (std::abs(enclosure_constraint(mesh, normals, curves, VertexId(v), s)) <=
        kEnclosureTolerance)
      continue;
    const std::vector<HalfedgeId> out = mesh.outgoing(VertexId(v));
    std::array<Eigen::Vector3d, 4> u;
    for (int i = 0; i < 4; ++i) u[i] = leaving_curve(curves, out[i]).t0.normalized();
    const Eigen::Vector3d d = (u[0] - u[2]).normalized();
    const Eigen::Vector3d e = (u[1] - u[3]).normalized();
    if (!(d.cross(e).dot(normals[v]) > 0)) continue;
    const std::array<Eigen::Vector3d, 4> turned = {d, e, -d, -e};
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector3d& t = tangent_at_tail(curves, out[i]);
      t = (starts_at_tail(out[i]) ? 1.0 : -1.0) * t.norm() * turned[i];
    }
    ++count;
  }
  return count;
}

// The vertex conditions on the curves, solved together for the tangent magnitudes s (per
// halfedge, at its tail) and a second fundamental form II_v at each interior vertex v of odd
// valence, starting from the least-squares fit of v's one-ring (second_fundamental_form.hpp):
// - interior, even valence: the enclosure constraint c_v = 0 (enclosure_constraint);
// - interior, odd valence: every leaving curve's normal curvature comes from II_v,
//     r_h = (A_h - s_h^2 II_v(u_h, u_h)) / |d_h| = 0,
//   A_h = n . X_h''(0) = 6 n . d_h + 2 s_far n . t_far as in enclosure_constraint. There the
//   corner conditions have exactly one solution, the cross slopes -II(t, m) of the one form the
//   curves' normal curvatures define (with three edges any three curvatures define one, however
//   inconsistent the curves are, as at the triangle centres quadrangulation adds), and those of
//   an inconsistent net turn edge normals over; tied to the fit, they are the slopes of a
//   surface close to the one-ring.
// Gauss-Newton steps of least change: ds = -W J^T (J W J^T)^-1 c with W = diag(s^2) for the
// magnitudes and (1 / mean chord at v)^2 for the coefficients of II_v (relative changes of
// both), each step's largest change capped at kEnclosureStep - 1. Without curvature, only the
// enclosure constraints. Returns the number of steps taken (kEnclosureSteps when it did not
// converge).
int solve_vertex_conditions(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                            std::vector<HermiteCurve>& curves, bool curvature) {
  std::vector<VertexId> even;
  std::vector<VertexId> odd;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_boundary(VertexId(v))) continue;
    if (mesh.valence(VertexId(v)) % 2 == 0)
      even.emplace_back(v);
    else if (curvature)
      odd.emplace_back(v);
  }
  std::size_t curved = 0;  // halfedges leaving odd vertices
  std::vector<SecondFundamentalForm> forms;
  std::vector<double> mean_chord;
  for (const VertexId v : odd) {
    forms.push_back(fit_second_fundamental_form(mesh, normals, v));
    double length = 0;
    for (const HalfedgeId h : mesh.outgoing(v))
      length += (mesh.position(mesh.head(h)) - mesh.position(v)).norm() / mesh.valence(v);
    curved += mesh.valence(v);
    mean_chord.push_back(length);
  }
  const Eigen::Index rows = static_cast<Eigen::Index>(curved + even.size());
  if (rows == 0) return 0;
  const Eigen::Index halfedges = static_cast<Eigen::Index>(mesh.num_halfedges());
  const Eigen::Index unknowns = halfedges + 3 * static_cast<Eigen::Index>(odd.size());
  for (int step = 0; step < kEnclosureSteps; ++step) {
    const Eigen::VectorXd s = tangent_magnitudes(curves);
    Eigen::VectorXd c(rows);
    std::vector<Eigen::Triplet<double>> entries;  // of J W^(1/2)
    Eigen::Index r = 0;
    for (std::size_t k = 0; k < odd.size(); ++k) {
      const Eigen::Vector3d& n = normals[odd[k].index()];
      for (const HalfedgeId h : mesh.outgoing(odd[k])) {
        const HermiteCurve lc = leaving_curve(curves, h);
        const Eigen::Vector3d u = lc.t0.normalized();
        const double chord = (lc.p1 - lc.p0).norm();
        const double si = s(h.value), far = s(h.value ^ 1);
        const double kappa = forms[k](u, u);
        c(r) = (n.dot(lc.derivative(0, 2)) - si * si * kappa) / chord;
        entries.emplace_back(r, h.value, -2 * si * kappa * si / chord);
        entries.emplace_back(r, h.value ^ 1, 2 * n.dot((-lc.t1).normalized()) * far / chord);
        const Eigen::Vector3d g =
            -si * si * forms[k].coefficient_gradient(u) / (chord * mean_chord[k]);
        for (int i = 0; i < 3; ++i)
          entries.emplace_back(r, halfedges + 3 * static_cast<Eigen::Index>(k) + i, g(i));
        ++r;
      }
    }
    std::vector<Eigen::Triplet<double>> enclosure;
    for (const VertexId v : even) {
      c(r) = enclosure_constraint(mesh, normals, curves, v, s, r, &enclosure);
      ++r;
    }
    for (const Eigen::Triplet<double>& t : enclosure)
      entries.emplace_back(t.row(), t.col(), t.value() * s(t.col()));
    if (c.cwiseAbs().maxCoeff() <= kEnclosureTolerance) return step;
    Eigen::SparseMatrix<double> j(rows, unknowns);
    j.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseMatrix<double> normal = j * j.transpose();
    // vertices where the constraint is stationary (symmetric stars) make it singular
    const double ridge = 1e-12 * std::max(1.0, normal.diagonal().maxCoeff());
    for (Eigen::Index i = 0; i < rows; ++i) normal.coeffRef(i, i) += ridge;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
    if (ldlt.info() != Eigen::Success) return kEnclosureSteps;
    Eigen::VectorXd y = -(j.transpose() * ldlt.solve(c));  // relative changes
    const double largest = y.cwiseAbs().maxCoeff();
    if (largest > kEnclosureStep - 1) y *= (kEnclosureStep - 1) / largest;
    for (Eigen::Index h = 0; h < halfedges; ++h)
      tangent_at_tail(curves, HalfedgeId(static_cast<std::int32_t>(h))) *= 1 + y(h);
    for (std::size_t k = 0; k < odd.size(); ++k)
      forms[k].coefficients +=
          y.segment<3>(halfedges + 3 * static_cast<Eigen::Index>(k)) / mean_chord[k];
  }
  return kEnclosureSteps;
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

double slope_at(const std::vector<EndCrossSlopes>& slopes, HalfedgeId h) {
  const EndCrossSlopes& s = slopes[h.value / 2];
  return starts_at_tail(h) ? s.start : s.end;
}

double& slope_at(std::vector<EndCrossSlopes>& slopes, HalfedgeId h) {
  EndCrossSlopes& s = slopes[h.value / 2];
  return starts_at_tail(h) ? s.start : s.end;
}

// Moves the end cross slopes of the edges at v the least that makes every patch corner at v
// consistent, each change weighted by its cost to that edge's normal energy (an edge that
// cannot follow keeps its slope); returns the remaining largest corner residual.
double make_vertex_consistent(const PolyMesh& mesh, const CurveNet& net, VertexId v,
                              const std::vector<EndCrossSlopes>& costs,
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
  // least change weighted by what it costs each edge's normal: g += D z, min |z|
  Eigen::VectorXd weight(k);
  for (int i = 0; i < k; ++i) {
    const double cost = slope_at(costs, out[i]);
    weight(i) = std::isfinite(cost) ? 1 / std::sqrt(std::max(cost, kLeastCost)) : 0.0;
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(rows * weight.asDiagonal());
  g += weight.cwiseProduct(cod.solve(rhs - rows * g));
  for (int i = 0; i < k; ++i) slope_at(slopes, out[i]) = g(i);
  return (rows * g - rhs).cwiseAbs().maxCoeff();
}

}  // namespace

EdgeNet oriented(const CurveNet& net, const PolyMesh& mesh, HalfedgeId h) {
  const EdgeNet& e = net.edges[mesh.edge(h).index()];
  if (starts_at_tail(h)) return e;
  return {reversed(e.curve), reversed(e.normal)};
}

CurveNet build_curve_net(const PolyMesh& mesh, std::span<const Eigen::Vector3d> vertex_normals,
                         bool curvature_conditions, TangentLength tangent_length) {
  CurveNet net;
  net.tangent_length = tangent_length;
  std::vector<HermiteCurve> curves(mesh.num_edges());
  base::parallel_for_lowest_error(mesh.num_edges(), [&](std::size_t e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const VertexId a = mesh.tail(h);
    const VertexId b = mesh.head(h);
    curves[e] = edge_curve(mesh.position(a), vertex_normals[a.index()], mesh.position(b),
                           vertex_normals[b.index()], tangent_length);
    if (curves[e].t0.isZero() || curves[e].t1.isZero())
      throw InputError("edge " + std::to_string(e) + " (vertices " + std::to_string(a.index()) +
                       " and " + std::to_string(b.index()) +
                       ", counted from 0) is parallel to the normal at vertex " +
                       std::to_string(curves[e].t0.isZero() ? a.index() : b.index()) +
                       ": no tangent orthogonal to that normal points along it");
  });
  const std::vector<HermiteCurve> chord_curves = curves;
  if (curvature_conditions) {
    net.vertex_condition_steps = solve_vertex_conditions(mesh, vertex_normals, curves, true);
    net.curvature_conditions = net.vertex_condition_steps < kEnclosureSteps;
  }
  if (!net.curvature_conditions) {
    curves = chord_curves;
    net.vertex_condition_steps = solve_vertex_conditions(mesh, vertex_normals, curves, false);
  }
  if (net.vertex_condition_steps == kEnclosureSteps) {
    curves = chord_curves;
    net.collinear_vertices = make_opposite_tangents_collinear(mesh, vertex_normals, curves);
    net.vertex_condition_steps = solve_vertex_conditions(mesh, vertex_normals, curves, false);
  }
  net.edges.resize(mesh.num_edges());
  std::vector<EndCrossSlopes> slopes(mesh.num_edges());
  std::vector<EndCrossSlopes> costs(mesh.num_edges());
  base::parallel_for_lowest_error(mesh.num_edges(), [&](std::size_t e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const Eigen::Vector3d& na = vertex_normals[mesh.tail(h).index()];
    const Eigen::Vector3d& nb = vertex_normals[mesh.head(h).index()];
    const CubicNormalFit fit = minimal_cubic_normal(curves[e], na, nb);
    net.edges[e] = {curves[e], fit.normal};
    slopes[e] = end_cross_slopes(curves[e], fit.normal);
    costs[e] = cross_slope_costs(curves[e], na, nb);
  });
  // Each vertex moves only the slopes at its own ends of its edges.
  net.vertex_residual.resize(mesh.num_vertices());
  base::parallel_for_lowest_error(mesh.num_vertices(), [&](std::size_t v) {
    net.vertex_residual[v] = make_vertex_consistent(mesh, net, VertexId(v), costs, slopes);
  });
  std::vector<double> residual(mesh.num_edges());
  std::vector<char> overturned(mesh.num_edges());
  base::parallel_for_lowest_error(mesh.num_edges(), [&](std::size_t e) {
    EdgeNet& edge = net.edges[e];
    const CubicNormalFit fit =
        cubic_normal_with_cross_slopes(edge.curve, edge.normal.n0, edge.normal.n1, slopes[e]);
    edge.normal = fit.normal;
    residual[e] = fit.residual;
    overturned[e] = turns_over(edge.normal);
  });
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    net.max_orthogonality_residual = std::max(net.max_orthogonality_residual, residual[e]);
    if (overturned[e]) net.overturned.emplace_back(e);
  }
  return net;
}

}  // namespace meshspline::biquartic
