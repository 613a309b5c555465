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
  std::size_t folded_faces = 0;      // zero area, corners put into the face across a side
  std::size_t dropped_faces = 0;     // degenerate after merging and not folded
  std::size_t removed_vertices = 0;  // no longer used by any face
  std::size_t reversed_faces = 0;    // flipped to agree with their neighbours
  std::size_t split_vertices = 0;    // duplicated to make the surface manifold/orientable
  // One line per repair that changed something, its count after the verb: "merged 12
  // coincident vertices (...)".
  std::vector<std::string> actions;
};

// In this order: merges vertices closer than options.merge_tolerance * diagonal; removes faces
// that are degenerate (see validate()): a zero-area face whose corners lie along its longest
// side is folded into the face across that side (which gains them as straight corners, so a
// closed surface stays closed), any other is dropped; removes unused vertices; orients the faces
// consistently (CGAL::Polygon_mesh_processing::orient_polygon_soup, which splits
// non-manifold vertices and edges to do so). Throws InputError if no face is left or the
// tolerance is not in [0, 1).
RepairResult repair(const PolygonSoup& soup, const RepairOptions& options = {});

// The advice an error gives when repair() fixes what it refuses: "run `meshspline repair
// mesh.off -o mesh_repaired.obj`, or build with --repair" (MESH when the soup has no source).
std::string repair_advice(const PolygonSoup& soup);

}  // namespace meshspline
