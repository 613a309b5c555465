#include "meshspline/self_intersection.hpp"

#include <tbb/parallel_for.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "analysis/patch_bounds.hpp"
#include "analysis/point_grid.hpp"
#include "analysis/tessellation_grid.hpp"
#include "analysis/validate_patches.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/boundary_matching.hpp"
#include "meshspline/error.hpp"

namespace meshspline {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;  // info: triangle index

// Triangles meeting within this many tessellation tolerances of a shared curve or point touch
// there (see the header).
constexpr double kSharedBand = 4;

// A patch's tessellation: two triangles per grid cell, cell (i, j) holding triangles 2 c and
// 2 c + 1 with c = i * cells_v + j.
struct PatchMesh {
  analysis::TessellationGrid grid;
  double tolerance = 0;        // a length: the grid's largest distance from the surface
  std::vector<int> triangles;  // the non-degenerate ones, ascending
  CGAL::Bbox_3 bbox;

  int cells_v() const { return static_cast<int>(grid.v.size()) - 1; }
};

Kernel::Point_3 cgal_point(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

Triangle triangle(const PatchMesh& mesh, int t) {
  const int cell = t / 2;
  const std::size_t i = static_cast<std::size_t>(cell / mesh.cells_v());
  const std::size_t j = static_cast<std::size_t>(cell % mesh.cells_v());
  const analysis::TessellationGrid& g = mesh.grid;
  if (t % 2 == 0) {
    return {cgal_point(g.point(i, j)), cgal_point(g.point(i + 1, j)),
            cgal_point(g.point(i + 1, j + 1))};
  }
  return {cgal_point(g.point(i, j)), cgal_point(g.point(i + 1, j + 1)),
          cgal_point(g.point(i, j + 1))};
}

// Triangles of the same or touching grid cells (|di|, |dj| <= 1), which share a grid point
// or edge or come close to it.
bool cells_touch(const PatchMesh& mesh, int s, int t) {
  const int cs = s / 2, ct = t / 2, n = mesh.cells_v();
  return std::abs(cs / n - ct / n) <= 1 && std::abs(cs % n - ct % n) <= 1;
}

// h: the largest distance between the patch's corners, or its control points' extent when they
// coincide.
double patch_size(const BSplineSurface& s) {
  const std::array<Eigen::Vector3d, 4> corners{
      s.evaluate(s.u_start(), s.v_start()), s.evaluate(s.u_end(), s.v_start()),
      s.evaluate(s.u_end(), s.v_end()), s.evaluate(s.u_start(), s.v_end())};
  double h = 0;
  for (const Eigen::Vector3d& a : corners) {
    for (const Eigen::Vector3d& b : corners) h = std::max(h, (a - b).norm());
  }
  return h > 0 ? h : mesh::bounding_box_diagonal(s.control_points());
}

PatchMesh tessellate(const BSplineSurface& surface, const SelfIntersectionOptions& options) {
  PatchMesh mesh;
  mesh.tolerance = options.tolerance * patch_size(surface);
  if (!(mesh.tolerance > 0)) return mesh;  // a patch that is one point has no triangles
  mesh.grid = analysis::tessellation_grid(surface, mesh.tolerance, options.max_segments_per_span);
  const int triangles = 2 * (static_cast<int>(mesh.grid.u.size()) - 1) * mesh.cells_v();
  for (int t = 0; t < triangles; ++t) {
    const Triangle tri = triangle(mesh, t);
    if (tri.is_degenerate()) continue;  // on a collapsed side: a segment of its neighbours
    mesh.triangles.push_back(t);
    mesh.bbox += tri.bbox();
  }
  return mesh;
}

// The grid points along a side (in any order; see PatchSide).
std::vector<Eigen::Vector3d> side_points(const analysis::TessellationGrid& g, PatchSide side) {
  const std::size_t last_i = g.u.size() - 1, last_j = g.v.size() - 1;
  std::vector<Eigen::Vector3d> points;
  if (side == PatchSide::kSouth || side == PatchSide::kNorth) {
    const std::size_t j = side == PatchSide::kSouth ? 0 : last_j;
    for (std::size_t i = 0; i <= last_i; ++i) points.push_back(g.point(i, j));
  } else {
    const std::size_t i = side == PatchSide::kWest ? 0 : last_i;
    for (std::size_t j = 0; j <= last_j; ++j) points.push_back(g.point(i, j));
  }
  return points;
}

// Corner k of the grid (see PatchSide).
std::array<Eigen::Vector3d, 4> corner_points(const analysis::TessellationGrid& g) {
  const std::size_t i = g.u.size() - 1, j = g.v.size() - 1;
  return {g.point(0, 0), g.point(i, 0), g.point(i, j), g.point(0, j)};
}

// Where two patches (or one with itself) legitimately touch.
struct SharedBoundary {
  std::vector<std::vector<Eigen::Vector3d>> curves;  // polylines of grid points
  std::vector<Eigen::Vector3d> points;
};
using PatchPair = std::pair<int, int>;  // first <= second

double distance_to_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((x - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - x).norm();
}

bool near_shared(const SharedBoundary& shared, const Eigen::Vector3d& x, double band) {
  for (const Eigen::Vector3d& p : shared.points) {
    if ((p - x).norm() <= band) return true;
  }
  for (const std::vector<Eigen::Vector3d>& curve : shared.curves) {
    for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
      if (distance_to_segment(x, curve[k], curve[k + 1]) <= band) return true;
    }
  }
  return false;
}

// The sides that meet: the set's adjacency, or for a set without one (read from STEP or IGES)
// the sides the geometric matcher pairs within 1e-6 D, the continuity checker's default.
std::vector<PatchAdjacency> sides_that_meet(const PatchSet& patches) {
  if (!patches.adjacency.empty() || patches.patches.size() < 2) return patches.adjacency;
  const double tolerance = 1e-6 * analysis::control_point_diagonal(patches);
  std::vector<PatchAdjacency> sides;
  for (const BoundaryMatch& match : match_boundaries(patches, tolerance).matches)
    sides.push_back(match.sides);
  return sides;
}

std::map<PatchPair, SharedBoundary> shared_boundaries(const PatchSet& patches,
                                                      const std::vector<PatchMesh>& meshes) {
  std::map<PatchPair, SharedBoundary> shared;
  auto has_grid = [&](std::size_t p) { return !meshes[p].grid.points.empty(); };
  for (const PatchAdjacency& adjacency : sides_that_meet(patches)) {
    const std::size_t a = adjacency.a.patch.index(), b = adjacency.b.patch.index();
    if (!adjacency.a.patch.valid() || !adjacency.b.patch.valid() || a >= patches.patches.size() ||
        b >= patches.patches.size()) {
      throw InputError("adjacency names patch " + std::to_string(adjacency.a.patch.value) + " or " +
                       std::to_string(adjacency.b.patch.value) + " of " +
                       std::to_string(patches.patches.size()));
    }
    if (!has_grid(a) || !has_grid(b)) continue;
    SharedBoundary& s = shared[std::minmax(static_cast<int>(a), static_cast<int>(b))];
    s.curves.push_back(side_points(meshes[a].grid, adjacency.a.side));
    s.curves.push_back(side_points(meshes[b].grid, adjacency.b.side));
  }
  // Corners within either patch's tolerance of each other: a shared vertex, or a collapsed side.
  std::vector<Eigen::Vector3d> corners;
  std::vector<int> owner;
  double largest = 0;
  for (std::size_t p = 0; p < meshes.size(); ++p) {
    if (!has_grid(p)) continue;
    for (const Eigen::Vector3d& c : corner_points(meshes[p].grid)) {
      corners.push_back(c);
      owner.push_back(static_cast<int>(p));
    }
    largest = std::max(largest, meshes[p].tolerance);
  }
  if (corners.empty()) return shared;
  const analysis::PointGrid grid(corners, largest);
  for (std::size_t c = 0; c < corners.size(); ++c) {
    for (int d : grid.within(corners[c], largest)) {
      if (static_cast<std::size_t>(d) <= c) continue;
      const int a = owner[c], b = owner[static_cast<std::size_t>(d)];
      const double reach = std::max(meshes[static_cast<std::size_t>(a)].tolerance,
                                    meshes[static_cast<std::size_t>(b)].tolerance);
      if ((corners[c] - corners[static_cast<std::size_t>(d)]).norm() > reach) continue;
      SharedBoundary& s = shared[std::minmax(a, b)];
      s.points.push_back(corners[c]);
      s.points.push_back(corners[static_cast<std::size_t>(d)]);
    }
  }
  return shared;
}

// The vertices of a triangle-triangle intersection (a point, segment, triangle or polygon),
// constructed exactly: where triangles are nearly coplanar, as they are along a shared side,
// floating-point constructions can land far off.
std::vector<Eigen::Vector3d> intersection_vertices(const Triangle& a, const Triangle& b) {
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  const CGAL::Cartesian_converter<Kernel, Exact> to_exact;
  const auto result = CGAL::intersection(to_exact(a), to_exact(b));
  std::vector<Exact::Point_3> points;
  if (const auto* p = result ? boost::get<Exact::Point_3>(&*result) : nullptr) {
    points = {*p};
  } else if (const auto* s = result ? boost::get<Exact::Segment_3>(&*result) : nullptr) {
    points = {s->source(), s->target()};
  } else if (const auto* t = result ? boost::get<Exact::Triangle_3>(&*result) : nullptr) {
    points = {t->vertex(0), t->vertex(1), t->vertex(2)};
  } else if (result) {
    points = boost::get<std::vector<Exact::Point_3>>(*result);
  }
  std::vector<Eigen::Vector3d> vertices;
  for (const Exact::Point_3& p : points) {
    vertices.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return vertices;
}

Eigen::Vector3d vertex(const Triangle& t, int k) {
  return {t.vertex(k).x(), t.vertex(k).y(), t.vertex(k).z()};
}

// The part of triangle a inside the prism over triangle b (b extruded along its normal), widened
// by slack: a convex polygon that holds a's intersection with b, made by clipping, which is
// stable where the planes are nearly parallel (Sutherland-Hodgman; each new point is a convex
// combination of two of a's points).
std::vector<Eigen::Vector3d> clipped_to_prism(const Triangle& a, const Triangle& b, double slack) {
  std::vector<Eigen::Vector3d> polygon{vertex(a, 0), vertex(a, 1), vertex(a, 2)};
  const Eigen::Vector3d n = (vertex(b, 1) - vertex(b, 0)).cross(vertex(b, 2) - vertex(b, 0));
  for (int k = 0; k < 3 && !polygon.empty(); ++k) {
    const Eigen::Vector3d p = vertex(b, k);
    const Eigen::Vector3d inward = n.cross(vertex(b, (k + 1) % 3) - p).normalized();
    auto inside = [&](const Eigen::Vector3d& x) { return (x - p).dot(inward) + slack; };
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector3d& x = polygon[i];
      const Eigen::Vector3d& y = polygon[(i + 1) % polygon.size()];
      const double dx = inside(x), dy = inside(y);
      if (dx >= 0) kept.push_back(x);
      if ((dx >= 0) != (dy >= 0)) kept.push_back(x + (dx / (dx - dy)) * (y - x));
    }
    polygon = std::move(kept);
  }
  return polygon;
}

struct PairResult {
  int count = 0;
  std::pair<int, int> first{std::numeric_limits<int>::max(), 0};  // lowest triangle pair
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// Boxes of the mesh's triangles that overlap region, made when needed (they would outweigh
// the grid points if kept).
std::vector<Box> boxes_meeting(const PatchMesh& mesh, const CGAL::Bbox_3& region) {
  std::vector<Box> result;
  for (int t : mesh.triangles) {
    const CGAL::Bbox_3 box = triangle(mesh, t).bbox();
    if (CGAL::do_overlap(box, region)) result.emplace_back(box, t);
  }
  return result;
}

PairResult intersect_pair(const PatchMesh& ma, const PatchMesh& mb, bool same,
                          const SharedBoundary* shared) {
  PairResult result;
  const double band = kSharedBand * std::max(ma.tolerance, mb.tolerance);
  auto near = [&](const std::vector<Eigen::Vector3d>& points) {
    return !points.empty() && std::all_of(points.begin(), points.end(), [&](const auto& x) {
      return near_shared(*shared, x, band);
    });
  };
  auto test = [&](const Box& x, const Box& y) {
    int s = x.info(), t = y.info();
    if (same) {
      if (s > t) std::swap(s, t);
      if (cells_touch(ma, s, t)) return;
    }
    const Triangle a = triangle(ma, s), b = triangle(mb, t);
    if (!CGAL::do_intersect(a, b)) return;
    // Near a shared boundary: a polygon that holds the intersection and lies in the band
    // settles it cheaply; otherwise the exact intersection decides.
    if (shared && (near(clipped_to_prism(a, b, band / 64)) ||
                   near(clipped_to_prism(b, a, band / 64)) || near(intersection_vertices(a, b)))) {
      return;
    }
    ++result.count;
    result.first = std::min(result.first, std::make_pair(s, t));
  };
  if (same) {
    std::vector<Box> boxes = boxes_meeting(ma, ma.bbox);
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  } else {
    std::vector<Box> boxes_a = boxes_meeting(ma, mb.bbox);
    std::vector<Box> boxes_b = boxes_meeting(mb, ma.bbox);
    CGAL::box_intersection_d(boxes_a.begin(), boxes_a.end(), boxes_b.begin(), boxes_b.end(), test);
  }
  if (result.count > 0) {
    const std::vector<Eigen::Vector3d> vertices =
        intersection_vertices(triangle(ma, result.first.first), triangle(mb, result.first.second));
    for (const Eigen::Vector3d& v : vertices)
      result.point += v / static_cast<double>(vertices.size());
  }
  return result;
}

// Patch pairs whose tessellations' boxes overlap, and every patch with itself, sorted.
std::vector<PatchPair> candidate_pairs(const std::vector<PatchMesh>& meshes) {
  std::vector<Box> boxes;
  std::vector<PatchPair> pairs;
  for (std::size_t p = 0; p < meshes.size(); ++p) {
    if (meshes[p].triangles.empty()) continue;
    boxes.emplace_back(meshes[p].bbox, static_cast<int>(p));
    pairs.emplace_back(static_cast<int>(p), static_cast<int>(p));
  }
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    pairs.push_back(std::minmax(x.info(), y.info()));
  });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

SelfIntersections find_self_intersections(const PatchSet& patches,
                                          const SelfIntersectionOptions& options) {
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance)) {
    throw InputError("self-intersection tolerance must be positive and finite, not " +
                     std::to_string(options.tolerance));
  }
  if (options.max_segments_per_span < 1) {
    throw InputError("self-intersection max_segments_per_span must be at least 1, not " +
                     std::to_string(options.max_segments_per_span));
  }
  analysis::validate_patches(patches);
  std::vector<PatchMesh> meshes(patches.patches.size());
  tbb::parallel_for(std::size_t{0}, meshes.size(), [&](std::size_t p) {
    meshes[p] = tessellate(patches.patches[p].surface, options);
  });
  const std::map<PatchPair, SharedBoundary> shared = shared_boundaries(patches, meshes);
  const std::vector<PatchPair> pairs = candidate_pairs(meshes);
  std::vector<PairResult> results(pairs.size());
  tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t k) {
    const auto [a, b] = pairs[k];
    const auto found = shared.find(pairs[k]);
    results[k] =
        intersect_pair(meshes[static_cast<std::size_t>(a)], meshes[static_cast<std::size_t>(b)],
                       a == b, found == shared.end() ? nullptr : &found->second);
  });

  SelfIntersections report;
  for (std::size_t p = 0; p < meshes.size(); ++p) {
    report.triangles += static_cast<long long>(meshes[p].triangles.size());
    if (meshes[p].grid.capped) report.coarse_patches.emplace_back(p);
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (results[k].count == 0) continue;
    report.pairs.push_back(
        {PatchId(pairs[k].first), PatchId(pairs[k].second), results[k].point, results[k].count});
  }
  return report;
}

}  // namespace meshspline
