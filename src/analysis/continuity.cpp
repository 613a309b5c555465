#include "meshspline/continuity.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <string>

#include "analysis/boundary_slots.hpp"
#include "analysis/point_grid.hpp"
#include "analysis/side_samples.hpp"
#include "analysis/streamed_check.hpp"
#include "analysis/surface_sample.hpp"
#include "analysis/validate_patches.hpp"
#include "analysis/visit_isolated.hpp"
#include "base/parallel_for_lowest_error.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/boundary_matching.hpp"
#include "meshspline/error.hpp"
#include "spline/parameter_samples.hpp"

namespace meshspline {
namespace {

using analysis::SampleJumps;
using analysis::SurfaceSample;
using analysis::visit_isolated;

std::size_t side_index(const PatchBoundary& b) {
  return 4 * b.patch.index() + static_cast<std::size_t>(b.side);
}

// Corner index (4 * patch + k) where side b starts (end = false) or ends (end = true).
std::size_t corner_index(const PatchBoundary& b, bool end) {
  return 4 * b.patch.index() + (static_cast<std::size_t>(b.side) + (end ? 1 : 0)) % 4;
}

void validate_options(const ContinuityOptions& options) {
  if (options.samples < 2) {
    throw InputError("continuity check needs at least 2 samples per boundary, got " +
                     std::to_string(options.samples));
  }
  if (!(options.match_tolerance > 0 && options.match_tolerance < 1)) {
    throw InputError("match tolerance must lie in (0, 1) (relative to the diagonal), got " +
                     std::to_string(options.match_tolerance));
  }
  if (!(options.diagonal >= 0 && std::isfinite(options.diagonal))) {
    throw InputError("diagonal must be a finite length >= 0, got " +
                     std::to_string(options.diagonal));
  }
}

void validate_adjacency(const PatchSource& patches) {
  const auto check_side = [&](const PatchBoundary& b, std::size_t entry) {
    const int side = static_cast<int>(b.side);
    if (!b.patch.valid() || b.patch.index() >= patches.size() || side < 0 || side > 3) {
      throw InputError("adjacency entry " + std::to_string(entry) + " names patch " +
                       std::to_string(b.patch.value) + " side " + std::to_string(side) +
                       ", but the set has " + std::to_string(patches.size()) +
                       " patches with sides 0..3");
    }
  };
  for (std::size_t e = 0; e < patches.adjacency().size(); ++e) {
    check_side(patches.adjacency()[e].a, e);
    check_side(patches.adjacency()[e].b, e);
  }
}

// Largest value of each measure along a curve and where it occurs.
struct JumpAccumulator {
  Jumps max;
  JumpLocations at;
  int unmeasured_g1 = 0;
  int unmeasured_g2 = 0;

  static void raise(double value, double t, double& max_value, double& max_at) {
    if (value > max_value) {
      max_value = value;
      max_at = t;
    }
  }
  // Into the fields BoundaryContinuity and KnotLineContinuity share.
  template <class Curve>
  void store(int samples, Curve& curve) const {
    curve.samples = samples;
    curve.max = max;
    curve.at = at;
    curve.unmeasured_g1 = unmeasured_g1;
    curve.unmeasured_g2 = unmeasured_g2;
  }
  void add(const SampleJumps& jumps, double t) {
    raise(jumps.g0, t, max.g0, at.g0);
    if (jumps.g1) {
      raise(*jumps.g1, t, max.g1, at.g1);
    } else {
      ++unmeasured_g1;
    }
    if (jumps.g2_abs) {
      raise(*jumps.g2_abs, t, max.g2_abs, at.g2_abs);
      raise(*jumps.g2_rel, t, max.g2_rel, at.g2_rel);
    } else {
      ++unmeasured_g2;
    }
  }
};

// a and b: the samples of match.sides.a and match.sides.b (side_jets), as many as each.
BoundaryContinuity measure_boundary(const analysis::SideJets& a, const analysis::SideJets& b,
                                    const BoundaryMatch& match, double diagonal) {
  const int samples = static_cast<int>(a.size());
  JumpAccumulator accumulator;
  for (int i = 0; i < samples; ++i) {
    const SurfaceSample& sb = b[match.reversed ? samples - 1 - i : i];
    accumulator.add(analysis::measure_jumps(a[i], sb, match.reversed ? 1.0 : -1.0, diagonal),
                    spline::sample_parameter(i, samples, 0.0, 1.0));
  }
  BoundaryContinuity result;
  result.a = match.sides.a;
  result.b = match.sides.b;
  result.reversed = match.reversed;
  accumulator.store(samples, result);
  return result;
}

// Interior knots of multiplicity m with degree - m < 2 (less than C2 across them).
std::vector<KnotLineContinuity> knot_lines_of(const BSplineSurface& surface, PatchId patch) {
  std::vector<KnotLineContinuity> lines;
  for (int direction = 0; direction < 2; ++direction) {
    const std::vector<double>& knots = direction == 0 ? surface.knots_u() : surface.knots_v();
    const int degree = direction == 0 ? surface.degree_u() : surface.degree_v();
    const double start = direction == 0 ? surface.u_start() : surface.v_start();
    const double end = direction == 0 ? surface.u_end() : surface.v_end();
    for (std::size_t i = 0; i < knots.size();) {
      std::size_t j = i;
      while (j < knots.size() && knots[j] == knots[i]) ++j;
      const int multiplicity = static_cast<int>(j - i);
      if (knots[i] > start && knots[i] < end && degree - multiplicity < 2) {
        KnotLineContinuity line;
        line.patch = patch;
        line.direction = direction;
        line.knot = knots[i];
        line.multiplicity = multiplicity;
        lines.push_back(line);
      }
      i = j;
    }
  }
  return lines;
}

void measure_knot_line(const BSplineSurface& surface, int samples, double diagonal,
                       KnotLineContinuity& line) {
  JumpAccumulator accumulator;
  for (int i = 0; i < samples; ++i) {
    const SurfaceSample left =
        analysis::knot_line_sample(surface, line.direction, line.knot, i, samples, KnotSide::kLeft);
    const SurfaceSample right = analysis::knot_line_sample(surface, line.direction, line.knot, i,
                                                           samples, KnotSide::kRight);
    accumulator.add(analysis::measure_jumps(left, right, 1.0, diagonal),
                    spline::sample_parameter(i, samples, 0.0, 1.0));
  }
  accumulator.store(samples, line);
}

// What the report needs of every patch, kept from a first pass over them. Throws the error of
// the lowest patch without control points or that the source fails to make.
struct PatchSummaries {
  std::vector<SurfaceSample> corners;                       // corner k of patch p at 4 p + k
  std::vector<VertexId> vertices;                           // Patch::corners, at 4 p + k
  std::vector<std::vector<KnotLineContinuity>> knot_lines;  // per patch, not yet measured
  std::vector<analysis::SideSamples> sides;  // side k of patch p at 4 p + k, if asked for
  Eigen::AlignedBox3d box;                   // of all control points
};

PatchSummaries summarize(const PatchSource& source, bool with_sides) {
  const std::size_t n = source.size();
  PatchSummaries result;
  result.corners.resize(4 * n);
  result.vertices.resize(4 * n);
  result.knot_lines.resize(n);
  if (with_sides) result.sides.resize(4 * n);
  std::vector<Eigen::AlignedBox3d> boxes(n);
  base::parallel_for_lowest_error(n, [&](std::size_t p) {
    visit_isolated(source, PatchId(p), [&](const Patch& patch) {
      analysis::validate_patch(patch, p);
      const BSplineSurface& surface = patch.surface;
      boxes[p] = mesh::bounding_box(surface.control_points());
      for (int k = 0; k < 4; ++k) {
        result.corners[4 * p + k] = analysis::corner_sample(surface, k);
        result.vertices[4 * p + k] = patch.corners[k];
        if (with_sides) {
          result.sides[4 * p + k] = analysis::sample_side(surface, static_cast<PatchSide>(k));
        }
      }
      result.knot_lines[p] = knot_lines_of(surface, PatchId(p));
    });
  });
  for (const Eigen::AlignedBox3d& box : boxes) result.box.extend(box);
  return result;
}

// Offsets into a list grouped by patch: entries of patch p at [first[p], first[p + 1]).
std::vector<std::size_t> group_offsets(const std::vector<std::size_t>& counts) {
  std::vector<std::size_t> first(counts.size() + 1, 0);
  std::partial_sum(counts.begin(), counts.end(), first.begin() + 1);
  return first;
}

// The boundaries at each patch, ascending: those of patch p at entries[first[p]] ..
// entries[first[p + 1] - 1] (a boundary between two sides of one patch once).
struct Incidence {
  std::vector<std::size_t> first;
  std::vector<std::size_t> entries;
};

Incidence incidence_of(std::size_t patch_count, const std::vector<BoundaryMatch>& matches) {
  const auto for_each_patch = [](const BoundaryMatch& m, const auto& use) {
    use(m.sides.a.patch.index());
    if (m.sides.b.patch != m.sides.a.patch) use(m.sides.b.patch.index());
  };
  std::vector<std::size_t> count(patch_count, 0);
  for (const BoundaryMatch& m : matches) for_each_patch(m, [&](std::size_t p) { ++count[p]; });
  Incidence incidence;
  incidence.first = group_offsets(count);
  incidence.entries.resize(incidence.first.back());
  std::vector<std::size_t> next(incidence.first.begin(), incidence.first.end() - 1);
  for (std::size_t e = 0; e < matches.size(); ++e) {
    for_each_patch(matches[e], [&](std::size_t p) { incidence.entries[next[p]++] = e; });
  }
  return incidence;
}

std::size_t other_patch(const BoundaryMatch& m, std::size_t p) {
  return m.sides.a.patch.index() == p ? m.sides.b.patch.index() : m.sides.a.patch.index();
}

// The patches in breadth-first order through the boundaries, each component from its lowest
// patch; reach(p, q, e) is called where q is first reached, from p through boundary e.
template <class Reach>
std::vector<std::size_t> breadth_first_order(const Incidence& incidence,
                                             const std::vector<BoundaryMatch>& matches,
                                             const Reach& reach) {
  const std::size_t n = incidence.first.size() - 1;
  std::vector<std::size_t> order;
  order.reserve(n);
  std::vector<char> reached(n, 0);
  for (std::size_t root = 0; root < n; ++root) {
    if (reached[root]) continue;
    reached[root] = 1;
    std::size_t next = order.size();
    order.push_back(root);
    for (; next < order.size(); ++next) {
      const std::size_t p = order[next];
      for (std::size_t k = incidence.first[p]; k < incidence.first[p + 1]; ++k) {
        const std::size_t e = incidence.entries[k];
        const std::size_t q = other_patch(matches[e], p);
        if (!reached[q]) {
          reached[q] = 1;
          reach(p, q, e);
          order.push_back(q);
        }
      }
    }
  }
  return order;
}

double orientation_relation(const BoundaryMatch& m) {
  return m.reversed ? 1.0 : -1.0;  // a boundary met t to t flips the orientation
}

// The boundaries that contradict the orientation signs propagated through the others.
int orientation_conflicts(const std::vector<BoundaryMatch>& matches,
                          const std::vector<double>& sign) {
  int conflicts = 0;
  for (const BoundaryMatch& m : matches) {
    if (sign[m.sides.a.patch.index()] * orientation_relation(m) != sign[m.sides.b.patch.index()])
      ++conflicts;
  }
  return conflicts;
}

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), std::size_t{0});
  }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t x, std::size_t y) {
    x = find(x);
    y = find(y);
    if (x != y) parent[std::max(x, y)] = std::min(x, y);
  }
};

// Corner groups: corners linked through a shared boundary or closer than tolerance. Each
// group lists corner indices ascending; groups ordered by their first corner.
std::vector<std::vector<std::size_t>> corner_groups(const std::vector<SurfaceSample>& corners,
                                                    const std::vector<BoundaryMatch>& matches,
                                                    double tolerance) {
  UnionFind sets(corners.size());
  for (const BoundaryMatch& m : matches) {
    sets.unite(corner_index(m.sides.a, false), corner_index(m.sides.b, m.reversed));
    sets.unite(corner_index(m.sides.a, true), corner_index(m.sides.b, !m.reversed));
  }
  std::vector<Eigen::Vector3d> points(corners.size());
  for (std::size_t c = 0; c < corners.size(); ++c) points[c] = corners[c].jet.point;
  const analysis::PointGrid grid(points, tolerance);
  for (std::size_t c = 0; c < corners.size(); ++c) {
    for (int other : grid.within(points[c], tolerance)) {
      sets.unite(c, static_cast<std::size_t>(other));
    }
  }
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::size_t> group_of_root(corners.size(), corners.size());
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const std::size_t root = sets.find(c);
    if (group_of_root[root] == corners.size()) {
      group_of_root[root] = groups.size();
      groups.emplace_back();
    }
    groups[group_of_root[root]].push_back(c);
  }
  return groups;
}

// The corners' oriented normals and, where defined, shape operators in one common basis.
struct OrientedCorners {
  std::vector<Eigen::Vector3d> normals;
  std::vector<Eigen::Matrix2d> shapes;
  int unmeasured_g1 = 0;
  int unmeasured_g2 = 0;
};

OrientedCorners orient_corners(const std::vector<SurfaceSample>& corners,
                               const std::vector<std::size_t>& group,
                               const std::vector<double>& sign) {
  OrientedCorners result;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t c : group) {
    if (corners[c].normal) {
      result.normals.push_back(sign[c / 4] * *corners[c].normal);
      sum += result.normals.back();
    } else {
      ++result.unmeasured_g1;
    }
  }
  if (result.normals.empty()) {
    result.unmeasured_g2 = static_cast<int>(group.size());
    return result;
  }
  const Eigen::Vector3d normal = sum.norm() > 1e-8 ? sum.normalized() : result.normals.front();
  const analysis::TangentBasis basis =
      analysis::tangent_basis(normal, corners[group.front()].jet.su);
  for (std::size_t c : group) {
    const std::optional<Eigen::Matrix2d> shape =
        shape_operator_in_basis(corners[c].jet, basis.e1, basis.e2, sign[c / 4]);
    if (shape) {
      result.shapes.push_back(*shape);
    } else {
      ++result.unmeasured_g2;
    }
  }
  return result;
}

VertexContinuity measure_vertex(const std::vector<SurfaceSample>& corners,
                                const std::vector<std::size_t>& group,
                                const std::vector<double>& sign, double diagonal) {
  VertexContinuity vertex;
  vertex.position = corners[group.front()].jet.point;
  for (std::size_t c : group) vertex.corners.push_back({PatchId(c / 4), static_cast<int>(c % 4)});
  for (std::size_t i = 0; i < group.size(); ++i) {
    for (std::size_t j = i + 1; j < group.size(); ++j) {
      vertex.spread.g0 = std::max(
          vertex.spread.g0, (corners[group[i]].jet.point - corners[group[j]].jet.point).norm());
    }
  }
  vertex.spread.g0 /= diagonal;
  const OrientedCorners oriented = orient_corners(corners, group, sign);
  vertex.unmeasured_g1 = oriented.unmeasured_g1;
  vertex.unmeasured_g2 = oriented.unmeasured_g2;
  const std::vector<Eigen::Vector3d>& n = oriented.normals;
  for (std::size_t i = 0; i < n.size(); ++i) {
    for (std::size_t j = i + 1; j < n.size(); ++j) {
      vertex.spread.g1 = std::max(vertex.spread.g1, analysis::angle_between(n[i], n[j]));
    }
  }
  const std::vector<Eigen::Matrix2d>& s = oriented.shapes;
  double curvature = 1.0 / diagonal;
  for (std::size_t i = 0; i < s.size(); ++i) {
    curvature = std::max(curvature, analysis::spectral_norm(s[i]));
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      vertex.spread.g2_abs = std::max(vertex.spread.g2_abs, analysis::spectral_norm(s[i] - s[j]));
    }
  }
  vertex.spread.g2_rel = vertex.spread.g2_abs / curvature;
  return vertex;
}

InterpolationReport measure_interpolation(const std::vector<VertexId>& corner_vertices,
                                          const std::vector<SurfaceSample>& corners,
                                          const std::vector<std::vector<std::size_t>>& groups,
                                          const std::vector<double>& sign,
                                          std::span<const Eigen::Vector3d> positions,
                                          std::span<const Eigen::Vector3d> normals, double diagonal,
                                          double tolerance) {
  if (!normals.empty() && normals.size() != positions.size()) {
    throw InputError("interpolation check got " + std::to_string(normals.size()) + " normals for " +
                     std::to_string(positions.size()) + " vertices");
  }
  std::vector<std::vector<std::size_t>> corners_of_vertex(positions.size());
  for (std::size_t c = 0; c < corner_vertices.size(); ++c) {
    const VertexId v = corner_vertices[c];
    if (!v.valid()) continue;
    if (v.index() >= positions.size()) {
      throw InputError("patch " + std::to_string(c / 4) + " corner " + std::to_string(c % 4) +
                       " is mesh vertex " + std::to_string(v.value) + ", but the mesh has " +
                       std::to_string(positions.size()) + " vertices");
    }
    corners_of_vertex[v.index()].push_back(c);
  }
  std::vector<std::size_t> group_of_corner(corners.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t c : groups[g]) group_of_corner[c] = g;
  }
  std::vector<Eigen::Vector3d> points(corners.size());
  for (std::size_t c = 0; c < corners.size(); ++c) points[c] = corners[c].jet.point;
  const analysis::PointGrid grid(points, tolerance);

  // Per vertex: largest distance and normal angle, and the count of corners without normal.
  struct VertexResult {
    double distance = 0;
    std::optional<double> angle;
    int unmeasured = 0;
  };
  std::vector<VertexResult> results(positions.size());
  tbb::parallel_for(std::size_t{0}, positions.size(), [&](std::size_t v) {
    std::vector<std::size_t> mine = corners_of_vertex[v];
    if (mine.empty()) {
      std::size_t nearest = 0;
      double best = std::numeric_limits<double>::infinity();
      const auto consider = [&](std::size_t c) {
        const double d = (points[c] - positions[v]).norm();
        if (d < best) {
          best = d;
          nearest = c;
        }
      };
      const std::vector<int> near = grid.within(positions[v], tolerance);
      if (near.empty()) {
        for (std::size_t c = 0; c < points.size(); ++c) consider(c);
      } else {
        for (int c : near) consider(static_cast<std::size_t>(c));
      }
      mine = groups[group_of_corner[nearest]];
    }
    VertexResult& result = results[v];
    const bool prescribed = !normals.empty() && normals[v].norm() > 0;
    for (std::size_t c : mine) {
      result.distance = std::max(result.distance, (points[c] - positions[v]).norm());
      if (!prescribed) continue;
      if (corners[c].normal) {
        const double angle = analysis::angle_between(normals[v], sign[c / 4] * *corners[c].normal);
        result.angle = std::max(result.angle.value_or(0.0), angle);
      } else {
        ++result.unmeasured;
      }
    }
  });

  InterpolationReport report;
  report.vertices = static_cast<int>(positions.size());
  for (std::size_t v = 0; v < results.size(); ++v) {
    const double distance = results[v].distance / diagonal;
    if (!report.position_worst.valid() || distance > report.position_max) {
      report.position_max = distance;
      report.position_worst = VertexId(v);
    }
    if (results[v].angle &&
        (!report.normal_worst.valid() || *results[v].angle > report.normal_max)) {
      report.normal_max = *results[v].angle;
      report.normal_worst = VertexId(v);
    }
    report.unmeasured_normals += results[v].unmeasured;
  }
  report.has_normals = report.normal_worst.valid();
  return report;
}

template <class Item, class Value, class Applies>
Extreme extreme_of(const std::vector<Item>& items, Value value, Applies applies) {
  Extreme extreme;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!applies(items[i])) continue;
    const double x = value(items[i]);
    if (!extreme.applies() || x > extreme.value) {
      extreme.value = x;
      extreme.index = static_cast<int>(i);
    }
  }
  return extreme;
}

// Extremes of the four measures over boundaries or knot lines (which share these fields).
template <class Item>
void curve_extremes(const std::vector<Item>& items, Extreme& g0, Extreme& g1, Extreme& g2_abs,
                    Extreme& g2_rel) {
  const auto any = [](const Item&) { return true; };
  const auto has_g1 = [](const Item& x) { return x.unmeasured_g1 < x.samples; };
  const auto has_g2 = [](const Item& x) { return x.unmeasured_g2 < x.samples; };
  g0 = extreme_of(
      items, [](const Item& x) { return x.max.g0; }, any);
  g1 = extreme_of(
      items, [](const Item& x) { return x.max.g1; }, has_g1);
  g2_abs = extreme_of(
      items, [](const Item& x) { return x.max.g2_abs; }, has_g2);
  g2_rel = extreme_of(
      items, [](const Item& x) { return x.max.g2_rel; }, has_g2);
}

ContinuityMaxima maxima_of(const ContinuityReport& report) {
  ContinuityMaxima m;
  curve_extremes(report.boundaries, m.g0, m.g1, m.g2_abs, m.g2_rel);
  curve_extremes(report.knot_lines, m.interior_g0, m.interior_g1, m.interior_g2_abs,
                 m.interior_g2_rel);
  using V = VertexContinuity;
  const auto corner_count = [](const V& x) { return static_cast<int>(x.corners.size()); };
  const auto has_g1 = [&](const V& x) { return corner_count(x) - x.unmeasured_g1 >= 2; };
  const auto has_g2 = [&](const V& x) { return corner_count(x) - x.unmeasured_g2 >= 2; };
  const auto any = [](const V&) { return true; };
  m.vertex_g0 = extreme_of(
      report.vertices, [](const V& x) { return x.spread.g0; }, any);
  m.vertex_g1 = extreme_of(
      report.vertices, [](const V& x) { return x.spread.g1; }, has_g1);
  m.vertex_g2_abs = extreme_of(
      report.vertices, [](const V& x) { return x.spread.g2_abs; }, has_g2);
  m.vertex_g2_rel = extreme_of(
      report.vertices, [](const V& x) { return x.spread.g2_rel; }, has_g2);
  return m;
}

// Which sides meet as the source's adjacency says (every entry a match), and how many
// entries name each side.
BoundaryMatching provenance_matches(const std::vector<PatchAdjacency>& adjacency,
                                    std::size_t patch_count, std::vector<int>& uses) {
  BoundaryMatching matching;
  uses.assign(4 * patch_count, 0);
  for (const PatchAdjacency& entry : adjacency) {
    matching.matches.push_back({entry, true});
    ++uses[side_index(entry.a)];
    ++uses[side_index(entry.b)];
  }
  return matching;
}

// The sides the adjacency names twice or more, or never (degenerate or unmatched).
void classify_sides(const std::vector<int>& uses, const std::vector<char>& degenerate,
                    BoundaryMatching& matching) {
  for (std::size_t s = 0; s < uses.size(); ++s) {
    const PatchBoundary b{PatchId(s / 4), static_cast<PatchSide>(s % 4)};
    if (uses[s] > 1) {
      matching.multiply_matched.push_back(b);
    } else if (uses[s] == 0) {
      (degenerate[s] ? matching.degenerate : matching.unmatched).push_back(b);
    }
  }
}

// The second pass: each patch is made once more, in `order`, to measure its knot lines, test its
// sides no adjacency names for collapse (uses empty: not needed) and measure its boundaries: the
// first of a boundary's two patches leaves its side's samples in the boundary's slot, the second
// measures the boundary from both; with the slots full, the first makes the second beside it.
void measure_patches(const PatchSource& source, const std::vector<BoundaryMatch>& matches,
                     const Incidence& incidence, const std::vector<std::size_t>& order,
                     const std::vector<std::size_t>& first_line, const std::vector<int>& uses,
                     int samples, double diagonal, double tolerance, std::size_t cap,
                     ContinuityReport& report, std::vector<char>& degenerate,
                     analysis::SecondPassFigures& figures) {
  analysis::BoundarySlots slots(matches.size(), cap);
  std::atomic<std::size_t> partner_makes = 0;
  degenerate.assign(uses.size(), 0);
  const auto unnamed = [&](std::size_t side) { return !uses.empty() && uses[side] == 0; };
  const auto measure_patch = [&](std::size_t p) {
    const bool test_sides =
        unnamed(4 * p) || unnamed(4 * p + 1) || unnamed(4 * p + 2) || unnamed(4 * p + 3);
    if (first_line[p] == first_line[p + 1] && incidence.first[p] == incidence.first[p + 1] &&
        !test_sides) {
      return;
    }
    visit_isolated(source, PatchId(p), [&](const Patch& patch) {
      const BSplineSurface& surface = patch.surface;
      for (std::size_t k = first_line[p]; k < first_line[p + 1]; ++k) {
        measure_knot_line(surface, samples, diagonal, report.knot_lines[k]);
      }
      for (std::size_t s = 4 * p; s < 4 * p + 4; ++s) {
        if (unnamed(s)) {
          degenerate[s] = is_degenerate_side(surface, static_cast<PatchSide>(s % 4), tolerance);
        }
      }
      for (std::size_t k = incidence.first[p]; k < incidence.first[p + 1]; ++k) {
        const std::size_t e = incidence.entries[k];
        const BoundaryMatch& m = matches[e];
        const PatchBoundary& a = m.sides.a;
        const PatchBoundary& b = m.sides.b;
        if (a.patch == b.patch) {
          report.boundaries[e] =
              measure_boundary(analysis::side_jets(surface, a.side, samples),
                               analysis::side_jets(surface, b.side, samples), m, diagonal);
          continue;
        }
        if (slots.measured(e)) continue;
        const bool is_a = a.patch.index() == p;
        const PatchBoundary& other = is_a ? b : a;
        analysis::SideJets mine = analysis::side_jets(surface, (is_a ? a : b).side, samples);
        analysis::SideJets theirs;
        switch (slots.arrive(e, mine, theirs)) {
          case analysis::BoundarySlots::Arrival::kWaits:
          case analysis::BoundarySlots::Arrival::kMeasured:
            continue;
          case analysis::BoundarySlots::Arrival::kMakePartner:
            ++partner_makes;
            visit_isolated(source, other.patch, [&](const Patch& partner) {
              theirs = analysis::side_jets(partner.surface, other.side, samples);
            });
            break;
          case analysis::BoundarySlots::Arrival::kMeasure:
            break;
        }
        report.boundaries[e] = is_a ? measure_boundary(mine, theirs, m, diagonal)
                                    : measure_boundary(theirs, mine, m, diagonal);
      }
    });
  };
  // In windows of 64 patches a thread, so that the patches in progress lie in one stretch of the
  // order: otherwise each piece of it a thread takes has a front of its own, whose sides wait
  // (docs/checker.md). A window's errors are thrown before the next begins, as a loop would.
  const std::size_t window =
      64 * static_cast<std::size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
  for (std::size_t begin = 0; begin < order.size(); begin += window) {
    base::parallel_for_lowest_error(std::min(window, order.size() - begin),
                                    [&](std::size_t i) { measure_patch(order[begin + i]); });
  }
  figures.cap = cap;
  figures.most_waiting = slots.most_waiting();
  figures.most_waiting_bytes =
      figures.most_waiting * static_cast<std::size_t>(samples) * sizeof(SurfaceSample);
  figures.partner_makes = partner_makes;
}

ContinuityReport check(const PatchSource& source,
                       const std::optional<std::span<const Eigen::Vector3d>>& positions,
                       std::span<const Eigen::Vector3d> normals, const ContinuityOptions& options,
                       std::size_t waiting_sides_bytes, analysis::SecondPassFigures& figures) {
  validate_options(options);
  const std::size_t n = source.size();
  ContinuityReport report;
  report.patches = static_cast<int>(n);
  report.samples = options.samples;
  report.adjacency = options.adjacency;
  if (report.adjacency == AdjacencySource::kAuto) {
    report.adjacency =
        source.adjacency().empty() ? AdjacencySource::kGeometric : AdjacencySource::kProvenance;
  }
  const bool geometric = report.adjacency == AdjacencySource::kGeometric;

  validate_adjacency(source);  // before any patch is made
  PatchSummaries summaries = summarize(source, geometric);
  report.diagonal = options.diagonal > 0 ? options.diagonal : mesh::diagonal(summaries.box);
  if (n == 0) {
    if (positions) report.interpolation = InterpolationReport{};
    report.maxima = maxima_of(report);
    return report;
  }
  if (!(report.diagonal > 0)) {
    throw InputError("the patch set has no extent (all control points coincide)");
  }
  const double tolerance = options.match_tolerance * report.diagonal;

  std::vector<int> uses;
  BoundaryMatching matching = geometric ? analysis::match_side_samples(summaries.sides, tolerance)
                                        : provenance_matches(source.adjacency(), n, uses);
  summaries.sides = {};
  std::vector<std::size_t> line_count(n);
  for (std::size_t p = 0; p < n; ++p) {
    const std::vector<KnotLineContinuity>& lines = summaries.knot_lines[p];
    line_count[p] = lines.size();
    report.knot_lines.insert(report.knot_lines.end(), lines.begin(), lines.end());
  }
  summaries.knot_lines = {};
  report.boundaries.resize(matching.matches.size());
  // Read in breadth-first order, a boundary's second patch comes soon after its first, so that
  // few sides wait in the second pass whatever the order of the patches (docs/checker.md).
  const Incidence incidence = incidence_of(n, matching.matches);
  std::vector<double> sign(n, 1.0);
  const std::vector<std::size_t> order = breadth_first_order(
      incidence, matching.matches, [&](std::size_t p, std::size_t q, std::size_t e) {
        sign[q] = sign[p] * orientation_relation(matching.matches[e]);
      });
  const std::size_t side_bytes = static_cast<std::size_t>(options.samples) * sizeof(SurfaceSample);
  std::vector<char> degenerate;
  measure_patches(source, matching.matches, incidence, order, group_offsets(line_count), uses,
                  options.samples, report.diagonal, tolerance, waiting_sides_bytes / side_bytes,
                  report, degenerate, figures);
  if (!geometric) classify_sides(uses, degenerate, matching);
  report.unmatched = std::move(matching.unmatched);
  report.multiply_matched = std::move(matching.multiply_matched);
  report.degenerate = std::move(matching.degenerate);

  report.orientation_conflicts = orientation_conflicts(matching.matches, sign);
  const std::vector<SurfaceSample>& corners = summaries.corners;
  const std::vector<std::vector<std::size_t>> groups =
      corner_groups(corners, matching.matches, tolerance);
  std::vector<const std::vector<std::size_t>*> shared;
  for (const auto& group : groups) {
    if (group.size() >= 2) shared.push_back(&group);
  }
  report.vertices.resize(shared.size());
  tbb::parallel_for(std::size_t{0}, shared.size(), [&](std::size_t g) {
    report.vertices[g] = measure_vertex(corners, *shared[g], sign, report.diagonal);
  });

  if (positions) {
    report.interpolation = measure_interpolation(summaries.vertices, corners, groups, sign,
                                                 *positions, normals, report.diagonal, tolerance);
  }
  report.maxima = maxima_of(report);
  return report;
}

ContinuityReport check(const PatchSource& source,
                       const std::optional<std::span<const Eigen::Vector3d>>& positions,
                       std::span<const Eigen::Vector3d> normals, const ContinuityOptions& options) {
  analysis::SecondPassFigures figures;
  return check(source, positions, normals, options, analysis::kWaitingSidesBytes, figures);
}

}  // namespace

namespace analysis {

ContinuityReport check_continuity(const PatchSource& patches,
                                  const std::optional<std::span<const Eigen::Vector3d>>& positions,
                                  std::span<const Eigen::Vector3d> normals,
                                  const ContinuityOptions& options, std::size_t waiting_sides_bytes,
                                  SecondPassFigures& figures) {
  return check(patches, positions, normals, options, waiting_sides_bytes, figures);
}

}  // namespace analysis

ContinuityReport check_continuity(const PatchSource& patches, const ContinuityOptions& options) {
  return check(patches, std::nullopt, {}, options);
}

ContinuityReport check_continuity(const PatchSource& patches,
                                  std::span<const Eigen::Vector3d> vertex_positions,
                                  std::span<const Eigen::Vector3d> vertex_normals,
                                  const ContinuityOptions& options) {
  return check(patches, vertex_positions, vertex_normals, options);
}

ContinuityReport check_continuity(const PatchSet& patches, const ContinuityOptions& options) {
  return check(PatchSetSource(patches), std::nullopt, {}, options);
}

ContinuityReport check_continuity(const PatchSet& patches,
                                  std::span<const Eigen::Vector3d> vertex_positions,
                                  std::span<const Eigen::Vector3d> vertex_normals,
                                  const ContinuityOptions& options) {
  return check(PatchSetSource(patches), vertex_positions, vertex_normals, options);
}

const char* side_name(PatchSide side) {
  switch (side) {
    case PatchSide::kSouth:
      return "south";
    case PatchSide::kEast:
      return "east";
    case PatchSide::kNorth:
      return "north";
    case PatchSide::kWest:
      return "west";
  }
  return "invalid";
}

}  // namespace meshspline
