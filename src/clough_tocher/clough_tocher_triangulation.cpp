#include "meshspline/clough_tocher_triangulation.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <map>
#include <string>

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

int third_vertex(const Triangle& t, int a, int b) {
  for (int v : t)
    if (v != a && v != b) return v;
  return -1;
}

}  // namespace

std::vector<Triangle> delaunay_triangulation(const std::vector<Eigen::Vector2d>& sites) {
  std::vector<std::pair<Kernel::Point_2, int>> points;
  points.reserve(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i)
    points.emplace_back(Kernel::Point_2(sites[i].x(), sites[i].y()), static_cast<int>(i));
  std::vector<std::pair<Kernel::Point_2, int>> sorted = points;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second < b.second);
  });
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first)
      throw InputError("sites " + std::to_string(sorted[i - 1].second) + " and " +
                       std::to_string(sorted[i].second) + " coincide (both at " +
                       std::to_string(sites[sorted[i].second].x()) + ", " +
                       std::to_string(sites[sorted[i].second].y()) + ")");
  const Delaunay delaunay(points.begin(), points.end());
  if (delaunay.dimension() < 2)
    throw InputError("the " + std::to_string(sites.size()) +
                     " sites are collinear (or fewer than 3): there is no triangulation");
  std::vector<Triangle> triangles;
  triangles.reserve(delaunay.number_of_faces());
  for (auto f = delaunay.finite_faces_begin(); f != delaunay.finite_faces_end(); ++f)
    triangles.push_back(
        canonical({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()}));
  std::sort(triangles.begin(), triangles.end());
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
