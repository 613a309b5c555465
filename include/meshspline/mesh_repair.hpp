#pragma once
// Repairs of a polygon soup, done only when asked for and each one reported.
#include <string>
#include <vector>

#include "meshspline/mesh_soup.hpp"

namespace meshspline {

// Default distance, relative to the bounding-box diagonal, within which vertices are merged.
inline constexpr double kMergeRelTolerance = 1e-9;

struct RepairOptions {
  double merge_tolerance = kMergeRelTolerance;  // relative to the bounding-box diagonal
};

struct RepairResult {
  PolygonSoup soup;
  std::size_t merged_vertices = 0;   // vertices replaced by a coinciding one
  std::size_t dropped_faces = 0;     // degenerate after merging (repeated vertex, no area)
  std::size_t removed_vertices = 0;  // no longer used by any face
  std::size_t reversed_faces = 0;    // flipped to agree with their neighbours
  std::size_t split_vertices = 0;    // duplicated to make the surface manifold/orientable
  std::vector<std::string> actions;  // one sentence per repair that changed something
};

// In this order: merges vertices closer than options.merge_tolerance * diagonal, drops faces
// that are degenerate (see validate()), removes unused vertices, and orients the faces
// consistently (CGAL::Polygon_mesh_processing::orient_polygon_soup, which splits
// non-manifold vertices and edges to do so). Throws InputError if no face is left.
RepairResult repair(const PolygonSoup& soup, const RepairOptions& options = {});

}  // namespace meshspline
