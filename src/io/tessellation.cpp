#include "io/tessellation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>

#include "analysis/grid_jets.hpp"
#include "analysis/patch_bounds.hpp"
#include "base/parallel_for_lowest_error.hpp"
#include "meshspline/differential_geometry.hpp"
#include "meshspline/error.hpp"
#include "spline/parameter_samples.hpp"

namespace meshspline::io {

namespace {

// A control net with its knots, as far as derivative nets need it.
struct Net {
  int degree_u, degree_v;
  std::vector<double> knots_u, knots_v;
  int count_u, count_v;
  std::vector<Eigen::Vector3d> points;  // (i, j) at i * count_v + j

  const Eigen::Vector3d& at(int i, int j) const {
    return points[static_cast<std::size_t>(i * count_v + j)];
  }
};

Net transposed(const Net& net) {
  Net t{net.degree_v, net.degree_u, net.knots_v, net.knots_u, net.count_v, net.count_u, {}};
  t.points.resize(net.points.size());
  for (int i = 0; i < net.count_u; ++i)
    for (int j = 0; j < net.count_v; ++j)
      t.points[static_cast<std::size_t>(j * net.count_u + i)] = net.at(i, j);
  return t;
}

// Control net of S_u (Piegl & Tiller eq. 3.17, per row): Q_i = p (P_{i+1} - P_i) /
// (t_{i+p+1} - t_{i+1}), degree p - 1 on the knots without their first and last entries.
Net derivative_in_u(const Net& net) {
  const int p = net.degree_u;
  Net d{p - 1,       net.degree_v,    {net.knots_u.begin() + 1, net.knots_u.end() - 1},
        net.knots_v, net.count_u - 1, net.count_v,
        {}};
  for (int i = 0; i + 1 < net.count_u; ++i) {
    const double span = net.knots_u[i + p + 1] - net.knots_u[i + 1];
    for (int j = 0; j < net.count_v; ++j)
      d.points.push_back(span > 0 ? Eigen::Vector3d(p * (net.at(i + 1, j) - net.at(i, j)) / span)
                                  : Eigen::Vector3d::Zero());
  }
  return d;
}

// max |S_uu|, |S_uv|, |S_vv| over the patch, bounded by the derivative control nets (a
// B-spline lies in the convex hull of its control points).
std::array<double, 3> second_derivative_bounds(const BSplineSurface& s) {
  const Net net{s.degree_u(), s.degree_v(), s.knots_u(),       s.knots_v(),
                s.count_u(),  s.count_v(),  s.control_points()};
  const auto max_norm = [](const Net& n) {
    double m = 0;
    for (const Eigen::Vector3d& q : n.points) m = std::max(m, q.norm());
    return m;
  };
  const bool du = s.degree_u() >= 1 && s.count_u() >= 2;
  const bool dv = s.degree_v() >= 1 && s.count_v() >= 2;
  const double uu = s.degree_u() >= 2 ? max_norm(derivative_in_u(derivative_in_u(net))) : 0.0;
  const double vv =
      s.degree_v() >= 2 ? max_norm(derivative_in_u(derivative_in_u(transposed(net)))) : 0.0;
  const double uv = du && dv ? max_norm(derivative_in_u(transposed(derivative_in_u(net)))) : 0.0;
  return {uu, uv, vv};
}

int segments_for(double length, double bound, double tolerance) {
  // (length / n)^2 bound / 8 <= tolerance / 3
  const double n = length * std::sqrt(3.0 * bound / (8.0 * tolerance));
  return std::clamp(static_cast<int>(std::ceil(n)), 1, kMaxSegments);
}

std::array<int, 2> adaptive_counts(const BSplineSurface& s, double tolerance) {
  const auto [uu, uv, vv] = second_derivative_bounds(s);
  const double length_u = s.u_end() - s.u_start(), length_v = s.v_end() - s.v_start();
  int n = segments_for(length_u, uu, tolerance);
  int m = segments_for(length_v, vv, tolerance);
  // 2 h_u h_v M_uv / 8 <= T / 3 with h = L / n: scale both counts by the same factor.
  const double mixed = 2.0 * (length_u / n) * (length_v / m) * uv / 8.0;
  if (mixed > tolerance / 3.0) {
    const double grow = std::sqrt(mixed / (tolerance / 3.0));
    n = std::min(kMaxSegments, static_cast<int>(std::ceil(n * grow)));
    m = std::min(kMaxSegments, static_cast<int>(std::ceil(m * grow)));
  }
  return {n, m};
}

// Index of the count (0: along u, 1: along v) a side runs along.
int direction_of(PatchSide side) {
  return side == PatchSide::kSouth || side == PatchSide::kNorth ? 0 : 1;
}

int find_root(std::vector<int>& parent, int k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

// Position, normal and curvature of one grid vertex.
struct SampledVertex {
  Eigen::Vector3d position, normal;
  VertexCurvature curvature;
};

// From the jet at (u, v); at a singular point (a collapsed side) the normal and curvature come
// from a point moved slightly towards the patch centre.
SampledVertex sample(const BSplineSurface& s, double u, double v, SurfaceJet jet,
                     const std::function<SurfaceJet(double, double)>& evaluate) {
  SampledVertex out;
  out.position = jet.point;
  const double cu = 0.5 * (s.u_start() + s.u_end()), cv = 0.5 * (s.v_start() + s.v_end());
  for (double shift = 1e-6; !is_regular(jet) && shift < 1; shift *= 10)
    jet = evaluate(u + shift * (cu - u), v + shift * (cv - v));
  const std::optional<PrincipalCurvatures> k = principal_curvatures(jet);
  out.normal = unit_normal(jet).value_or(Eigen::Vector3d::Zero());
  if (k) out.curvature = {k->k1, k->k2, 0.5 * (k->k1 + k->k2), k->k1 * k->k2};
  return out;
}

// The (nu + 1) x (nv + 1) vertices of a patch, (i, j) at i (nv + 1) + j; the domain's ends
// exactly, so that shared corners are evaluated identically. The B-spline's jets on the grid
// at once (analysis::grid_jets), or the exact evaluator's point by point.
std::vector<SampledVertex> sample_patch(const BSplineSurface& s, int nu, int nv,
                                        const std::function<SurfaceJet(double, double)>& exact) {
  std::vector<double> us(static_cast<std::size_t>(nu + 1)), vs(static_cast<std::size_t>(nv + 1));
  for (int i = 0; i <= nu; ++i) us[i] = spline::sample_parameter(i, nu + 1, s.u_start(), s.u_end());
  for (int j = 0; j <= nv; ++j) vs[j] = spline::sample_parameter(j, nv + 1, s.v_start(), s.v_end());
  const auto evaluate = [&](double u, double v) {
    return exact ? exact(u, v) : surface_jet(s, u, v);
  };
  std::vector<SampledVertex> vertices;
  vertices.reserve(us.size() * vs.size());
  const std::vector<SurfaceJet> jets =
      exact ? std::vector<SurfaceJet>() : analysis::grid_jets(s, us, vs);
  for (std::size_t i = 0; i < us.size(); ++i) {
    for (std::size_t j = 0; j < vs.size(); ++j) {
      const SurfaceJet jet = exact ? exact(us[i], vs[j]) : jets[j * us.size() + i];
      vertices.push_back(sample(s, us[i], vs[j], jet, evaluate));
    }
  }
  return vertices;
}

// Merges boundary vertices closer than `tolerance`: the first vertex of a cluster (in
// creation order) represents it, so the result does not depend on hashing order.
class Welder {
 public:
  explicit Welder(double tolerance) : tolerance_(tolerance) {}

  // Returns the index of an earlier vertex within tolerance, or `index` after recording it.
  int weld(const Eigen::Vector3d& p, int index) {
    const Cell c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find({std::get<0>(c) + dx, std::get<1>(c) + dy, std::get<2>(c) + dz});
          if (it == cells_.end()) continue;
          for (const auto& [q, k] : it->second)
            if ((q - p).norm() <= tolerance_) return k;
        }
    cells_[c].push_back({p, index});
    return index;
  }

 private:
  using Cell = std::tuple<long long, long long, long long>;
  Cell cell_of(const Eigen::Vector3d& p) const {
    return {static_cast<long long>(std::floor(p.x() / tolerance_)),
            static_cast<long long>(std::floor(p.y() / tolerance_)),
            static_cast<long long>(std::floor(p.z() / tolerance_))};
  }
  double tolerance_;
  std::map<Cell, std::vector<std::pair<Eigen::Vector3d, int>>> cells_;
};

}  // namespace

std::vector<std::array<int, 2>> segment_counts(const PatchSet& patch_set,
                                               const TessellationOptions& options) {
  if (options.samples == 0 &&
      !(options.chord_tolerance > 0 && std::isfinite(options.chord_tolerance)))
    throw InputError("tessellation needs --samples N (N >= 2) or a chord tolerance > 0");
  if (options.samples != 0 && (options.samples < 2 || options.samples > kMaxSegments + 1))
    throw InputError("tessellation samples must lie in 2.." + std::to_string(kMaxSegments + 1) +
                     ", got " + std::to_string(options.samples));
  const std::size_t n = patch_set.patches.size();
  std::vector<int> counts(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<int, 2> c =
        options.samples != 0
            ? std::array<int, 2>{options.samples - 1, options.samples - 1}
            : adaptive_counts(patch_set.patches[i].surface, options.chord_tolerance);
    counts[2 * i] = c[0];
    counts[2 * i + 1] = c[1];
  }
  // Sides that meet form classes (union-find over the 2n directions); each class takes its
  // largest count, so that the samples along a shared side coincide.
  std::vector<int> parent(2 * n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const PatchAdjacency& a : patch_set.adjacency) {
    if (a.a.patch.index() >= n || a.b.patch.index() >= n)
      throw InputError("adjacency names patch " +
                       std::to_string(std::max(a.a.patch.value, a.b.patch.value)) + " of " +
                       std::to_string(n));
    const int x =
        find_root(parent, static_cast<int>(2 * a.a.patch.index()) + direction_of(a.a.side));
    const int y =
        find_root(parent, static_cast<int>(2 * a.b.patch.index()) + direction_of(a.b.side));
    parent[static_cast<std::size_t>(std::max(x, y))] = std::min(x, y);
  }
  std::vector<int> largest(2 * n, 0);
  for (std::size_t k = 0; k < 2 * n; ++k) {
    int& l = largest[static_cast<std::size_t>(find_root(parent, static_cast<int>(k)))];
    l = std::max(l, counts[k]);
  }
  std::vector<std::array<int, 2>> result(n);
  for (std::size_t i = 0; i < n; ++i)
    result[i] = {largest[static_cast<std::size_t>(find_root(parent, static_cast<int>(2 * i)))],
                 largest[static_cast<std::size_t>(find_root(parent, static_cast<int>(2 * i + 1)))]};
  return result;
}

Tessellation tessellate(const PatchSet& patch_set, const TessellationOptions& options,
                        const PatchEvaluator& exact) {
  const std::vector<std::array<int, 2>> counts = segment_counts(patch_set, options);
  Welder welder(kWeldTolerance * analysis::control_point_diagonal(patch_set));
  Tessellation mesh;
  // Blocks of patches sampled in parallel (B-splines only: the exact evaluator need not be
  // thread-safe), then welded in patch order, so the mesh is the same on any thread count.
  constexpr std::size_t kBlock = 1024;
  const std::size_t n = patch_set.patches.size();
  std::vector<std::vector<SampledVertex>> sampled;
  for (std::size_t block = 0; block < n; block += kBlock) {
    sampled.assign(std::min(kBlock, n - block), {});
    const auto sample_one = [&](std::size_t q) {
      const std::size_t p = block + q;
      const auto exact_at = [&](double u, double v) { return exact(p, u, v); };
      sampled[q] = sample_patch(patch_set.patches[p].surface, counts[p][0], counts[p][1],
                                exact ? std::function<SurfaceJet(double, double)>(exact_at)
                                      : std::function<SurfaceJet(double, double)>());
    };
    if (exact) {
      for (std::size_t q = 0; q < sampled.size(); ++q) sample_one(q);
    } else {
      base::parallel_for_lowest_error(sampled.size(), sample_one);
    }
    for (std::size_t q = 0; q < sampled.size(); ++q) {
      const int nu = counts[block + q][0], nv = counts[block + q][1];
      std::vector<int> index(static_cast<std::size_t>((nu + 1) * (nv + 1)));
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          const SampledVertex& vertex = sampled[q][static_cast<std::size_t>(i * (nv + 1) + j)];
          int k = static_cast<int>(mesh.positions.size());
          const bool on_boundary = i == 0 || j == 0 || i == nu || j == nv;
          if (on_boundary) k = welder.weld(vertex.position, k);
          if (k == static_cast<int>(mesh.positions.size())) {
            mesh.positions.push_back(vertex.position);
            mesh.normals.push_back(vertex.normal);
            mesh.curvatures.push_back(vertex.curvature);
          }
          index[static_cast<std::size_t>(i * (nv + 1) + j)] = k;
        }
      const auto at = [&](int i, int j) {
        return index[static_cast<std::size_t>(i * (nv + 1) + j)];
      };
      const auto add = [&](int a, int b, int c) {
        if (a != b && b != c && c != a) mesh.triangles.push_back({a, b, c});  // drop collapsed
      };
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
          // (u, v) counter-clockwise, hence counter-clockwise seen from S_u x S_v.
          add(at(i, j), at(i + 1, j), at(i + 1, j + 1));
          add(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
  }
  return mesh;
}

}  // namespace meshspline::io
