#pragma once
// The Delaunay triangulation together with the order in which CGAL inserted the sites (its
// spatial sort), so that later passes over the sites can follow the same coherent order.
#include <Eigen/Core>
#include <vector>

#include "meshspline/clough_tocher_interpolant.hpp"

namespace meshspline::clough_tocher {

struct OrderedDelaunay {
  std::vector<Triangle> triangles;  // as delaunay_triangulation returns them
  std::vector<int> order;           // every site once, neighbours in the plane mostly near
};

// delaunay_triangulation(sites) and the sites in the order CGAL keeps its vertices, the order
// it inserted them in (its spatial sort: Hilbert sorts of nested parts of the input,
// deterministic). Throws as delaunay_triangulation does.
OrderedDelaunay ordered_delaunay(const std::vector<Eigen::Vector2d>& sites);

}  // namespace meshspline::clough_tocher
