#include "meshspline/clough_tocher_triangulation.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <map>
#include <string>

#include "base/decimal.hpp"
#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;

Triangle canonical(const Triangle& t) {
  const int first = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
  return {t[first], t[(first + 1) % 3], t[(first + 2) % 3]};
}

using Edge = std::pair<int, int>;  // (smaller, larger) vertex index
Edge edge_key(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

// The triangles on each side of every edge: [0] has the edge as (small, large), [1] as
// (large, small); -1 where there is none.
std::map<Edge, std::array<int, 2>> edge_map(const std::vector<Triangle>& triangles) {
  std::map<Edge, std::array<int, 2>> edges;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      auto [it, inserted] = edges.try_emplace(edge_key(a, b), std::array<int, 2>{-1, -1});
      int& slot = it->second[a < b ? 0 : 1];
      if (slot >= 0)
        throw InputError(
            "triangles " + std::to_string(slot) + " and " + std::to_string(t) +
            " both traverse edge (" + std::to_string(a) + ", " + std::to_string(b) +
            ") in the same direction: the triangulation is non-manifold or inconsistently "
            "oriented there");
      slot = static_cast<int>(t);
    }
  }
  return edges;
}

// The triangles in lexicographic order, in linear time: bucketed by their first vertex, then
// each (small) bucket sorted.
std::vector<Triangle> sorted(const std::vector<Triangle>& triangles, std::size_t sites) {
  std::vector<int> start(sites + 1, 0);
  for (const Triangle& t : triangles) ++start[static_cast<std::size_t>(t[0]) + 1];
  for (std::size_t i = 0; i < sites; ++i) start[i + 1] += start[i];
  std::vector<int> fill(start.begin(), start.end() - 1);
  std::vector<Triangle> result(triangles.size());
  for (const Triangle& t : triangles) result[static_cast<std::size_t>(fill[t[0]]++)] = t;
  for (std::size_t i = 0; i < sites; ++i)
    std::sort(result.begin() + start[i], result.begin() + start[i + 1]);
  return result;
}

int third_vertex(const Triangle& t, int a, int b) {
  for (int v : t)
    if (v != a && v != b) return v;
  return -1;
}

// Sites that are collinear in exact arithmetic but not in floating point (lattice points of
// a resampling grid along a slanted boundary) give the convex hull triangles of nearly zero
// area. Boundary triangles with area below 1e-10 of their longest edge squared are
// removed until none is left; inside the hull Delaunay makes no such triangles.
std::vector<Triangle> without_hull_slivers(const std::vector<Eigen::Vector2d>& sites,
                                           std::vector<Triangle> triangles) {
  auto sliver = [&](const Triangle& t) {
    const Eigen::Vector2d a = sites[t[0]], b = sites[t[1]], c = sites[t[2]];
    const double area = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    return area < 1e-10 * longest;
  };
  if (std::none_of(triangles.begin(), triangles.end(), sliver)) return triangles;
  for (bool removed = true; removed;) {
    removed = false;
    std::map<Edge, int> count;
    for (const Triangle& t : triangles)
      for (int k = 0; k < 3; ++k) ++count[edge_key(t[k], t[(k + 1) % 3])];
    std::vector<Triangle> kept;
    for (const Triangle& t : triangles) {
      bool boundary = false;
      for (int k = 0; k < 3; ++k) boundary = boundary || count[edge_key(t[k], t[(k + 1) % 3])] == 1;
      if (boundary && sliver(t))
        removed = true;
      else
        kept.push_back(t);
    }
    triangles = std::move(kept);
  }
  return triangles;
}

}  // namespace

std::vector<Triangle> delaunay_triangulation(const std::vector<Eigen::Vector2d>& sites) {
  std::vector<std::pair<Kernel::Point_2, int>> points;
  points.reserve(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i)
    points.emplace_back(Kernel::Point_2(sites[i].x(), sites[i].y()), static_cast<int>(i));
  // Inserted along a Hilbert curve (CGAL's range insertion, with the cheaper middle split
  // instead of the median), each from the face of the one before. Insertion breaks cocircular
  // ties by a symbolic perturbation, so the triangulation does not depend on the order.
  using SortTraits = CGAL::Spatial_sort_traits_adapter_2<
      Kernel, CGAL::First_of_pair_property_map<std::pair<Kernel::Point_2, int>>>;
  CGAL::spatial_sort(points.begin(), points.end(), SortTraits(),
                     CGAL::Hilbert_sort_middle_policy());
  Delaunay delaunay;
  Delaunay::Face_handle hint;
  for (const auto& [point, index] : points) {
    const std::size_t before = delaunay.number_of_vertices();
    const Delaunay::Vertex_handle v = delaunay.insert(point, hint);
    if (delaunay.number_of_vertices() > before) v->info() = index;
    hint = v->face();
  }
  if (delaunay.number_of_vertices() < sites.size()) {  // CGAL merged coincident sites
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
      return a.first < b.first || (a.first == b.first && a.second < b.second);
    });
    for (std::size_t i = 1; i < points.size(); ++i)
      if (points[i].first == points[i - 1].first)
        throw InputError("sites " + std::to_string(points[i - 1].second) + " and " +
                         std::to_string(points[i].second) + " coincide (both at " +
                         base::decimal(sites[points[i].second].x()) + ", " +
                         base::decimal(sites[points[i].second].y()) + ")");
  }
  if (delaunay.dimension() < 2)
    throw InputError("the " + std::to_string(sites.size()) +
                     " sites are collinear (or fewer than 3): there is no triangulation");
  std::vector<Triangle> triangles;
  triangles.reserve(delaunay.number_of_faces());
  for (auto f = delaunay.finite_faces_begin(); f != delaunay.finite_faces_end(); ++f)
    triangles.push_back(
        canonical({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()}));
  return without_hull_slivers(sites, sorted(triangles, sites.size()));
}

std::vector<Triangle> consistently_oriented(std::vector<Triangle> triangles) {
  std::map<Edge, std::vector<int>> around;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      around[edge_key(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(static_cast<int>(t));
  for (const auto& [e, ts] : around)
    if (ts.size() > 2)
      throw InputError("edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) +
                       ") is shared by " + std::to_string(ts.size()) + " triangles");
  auto has_directed = [&](int t, int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (triangles[t][k] == a && triangles[t][(k + 1) % 3] == b) return true;
    return false;
  };
  std::vector<int> state(triangles.size(), 0);  // 0 unvisited, 1 placed
  for (std::size_t seed = 0; seed < triangles.size(); ++seed) {
    if (state[seed]) continue;
    state[seed] = 1;
    std::vector<int> queue = {static_cast<int>(seed)};
    while (!queue.empty()) {
      const int t = queue.back();
      queue.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        for (int u : around.at(edge_key(a, b))) {
          if (u == t) continue;
          if (!state[u]) {
            if (has_directed(u, a, b)) std::swap(triangles[u][1], triangles[u][2]);
            state[u] = 1;
            queue.push_back(u);
          } else if (has_directed(u, a, b)) {
            throw InputError("triangles " + std::to_string(t) + " and " + std::to_string(u) +
                             " cannot be oriented consistently: the surface is not orientable");
          }
        }
      }
    }
  }
  return triangles;
}

SwapStatistics swap_edges_for_energy(std::vector<Triangle>& triangles, const SwapTest& test,
                                     double relative_decrease, int max_passes) {
  std::map<Edge, std::array<int, 2>> edges = edge_map(triangles);
  std::vector<double> energy(triangles.size());
  SwapStatistics stats;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    energy[t] = test.energy(triangles[t]);
    stats.initial_energy += energy[t];
  }
  auto replace = [&](const Edge& e, int from, int to) {
    auto& sides = edges.at(e);
    for (int& s : sides)
      if (s == from) s = to;
  };
  while (stats.passes < max_passes) {
    ++stats.passes;
    std::vector<Edge> keys;
    keys.reserve(edges.size());
    for (const auto& [e, sides] : edges)
      if (sides[0] >= 0 && sides[1] >= 0) keys.push_back(e);
    int swaps_in_pass = 0;
    for (const Edge& e : keys) {
      const auto found = edges.find(e);
      if (found == edges.end()) continue;
      // t1 holds the edge as (a, b) = (small, large), t2 as (b, a).
      const int t1 = found->second[0], t2 = found->second[1];
      const int a = e.first, b = e.second;
      const int c = third_vertex(triangles[t1], a, b), d = third_vertex(triangles[t2], a, b);
      if (c == d || edges.count(edge_key(c, d))) continue;
      const Triangle n1 = {c, a, d}, n2 = {d, b, c};
      if (!test.allowed(n1, n2)) continue;
      const double before = energy[t1] + energy[t2];
      const double e1 = test.energy(n1), e2 = test.energy(n2);
      if (!(e1 + e2 < before - relative_decrease * std::abs(before) - 1e-300)) continue;
      // (b, c) moves from t1 to t2, (a, d) from t2 to t1.
      replace(edge_key(b, c), t1, t2);
      replace(edge_key(a, d), t2, t1);
      edges.erase(found);
      edges[edge_key(c, d)] = c < d ? std::array<int, 2>{t2, t1} : std::array<int, 2>{t1, t2};
      triangles[t1] = n1, triangles[t2] = n2;
      energy[t1] = e1, energy[t2] = e2;
      ++swaps_in_pass;
    }
    stats.swaps += swaps_in_pass;
    if (swaps_in_pass == 0) {
      stats.converged = true;
      break;
    }
  }
  for (double x : energy) stats.final_energy += x;
  return stats;
}

}  // namespace meshspline::clough_tocher
