#pragma once
// The interactive viewer: one self-contained HTML page (WebGL 2, no network at view time) of a
// result, with shading, zebra stripes, reflection lines and curvature maps, patch edges, the
// input mesh and the checker's worst places (docs/render.md, "Viewer"). The tessellation is the
// library's batched evaluation (sample_grid): k x k points per patch with their normals and
// principal curvatures.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "meshspline/continuity.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::render {

// The samples of all patches together that the default count per patch side stays within (it
// is at least 4, so beyond 25 000 patches the page holds more).
inline constexpr std::size_t kViewerSampleBudget = 400000;

// A marked place: "G0", "G1" or "G2", its figure as text, where it is.
struct ViewerMark {
  std::string kind;
  std::string label;
  Eigen::Vector3d position;
};

struct ViewerInput {
  std::string title;
  int samples = 0;               // per patch side, 2..65; 0: from kViewerSampleBudget
  std::optional<PolyMesh> mesh;  // drawn as wire and vertices
  std::vector<ViewerMark> marks;
};

// The places of the largest G0, G1 and G2 (relative) jumps the report found, at boundaries,
// vertices or knot lines (none where a measure does not apply or is zero).
std::vector<ViewerMark> worst_places(const PatchSet& patches, const ContinuityReport& report);

// The page. Throws InputError for an empty set or a sample count out of range.
std::string viewer_page(const PatchSet& patches, const ViewerInput& input);

}  // namespace meshspline::render
