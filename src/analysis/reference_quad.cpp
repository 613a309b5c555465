#include "analysis/reference_quad.hpp"

#include <algorithm>
#include <vector>

namespace meshspline::analysis {
namespace {

using Eigen::Vector3d;

// The input vertices the patch stands on: its face_corners where it has them, else its input
// face; empty when the mesh is not given or does not have them.
std::vector<VertexId> input_face(const Patch& patch, const PolygonSoup* mesh) {
  if (mesh == nullptr) return {};
  std::vector<VertexId> corners;
  for (const VertexId v : patch.face_corners) {
    if (v.valid()) corners.push_back(v);
  }
  if (corners.empty() && patch.face.valid() && patch.face.index() < mesh->faces.size())
    corners = mesh->faces[patch.face.index()];
  const bool known = std::all_of(corners.begin(), corners.end(),
                                 [&](VertexId v) { return v.index() < mesh->positions.size(); });
  return known ? corners : std::vector<VertexId>{};
}

// Position in the face's loop of v, or -1.
int loop_index(const std::vector<VertexId>& face, VertexId v) {
  const auto it = std::find(face.begin(), face.end(), v);
  return it == face.end() ? -1 : static_cast<int>(it - face.begin());
}

}  // namespace

std::array<Vector3d, 4> surface_corners(const BSplineSurface& s) {
  return {s.evaluate(s.u_start(), s.v_start()), s.evaluate(s.u_end(), s.v_start()),
          s.evaluate(s.u_end(), s.v_end()), s.evaluate(s.u_start(), s.v_end())};
}

double face_size(const Patch& patch, const std::array<Vector3d, 4>& corners,
                 const PolygonSoup* mesh) {
  const std::vector<VertexId> face = input_face(patch, mesh);
  const bool on_input_vertices =
      std::all_of(patch.corners.begin(), patch.corners.end(), [](VertexId v) { return v.valid(); });
  if (face.empty() || on_input_vertices) return largest_distance(corners);
  std::vector<Vector3d> points;
  for (const VertexId v : face) points.push_back(mesh->positions[v.index()]);
  return largest_distance(points);
}

BilinearQuad reference_quad(const Patch& patch, const std::array<Vector3d, 4>& corners,
                            const PolygonSoup* mesh) {
  const std::vector<VertexId> face = input_face(patch, mesh);
  if (face.empty()) return {corners};
  const auto position = [&](int i) {
    const int n = static_cast<int>(face.size());
    return mesh->positions[face[static_cast<std::size_t>((i % n + n) % n)].index()];
  };
  int on_face = 0, added = 0, at = -1;
  for (int k = 0; k < 4; ++k) {
    if (!patch.corners[k].valid()) {
      ++added;
    } else if (loop_index(face, patch.corners[k]) >= 0) {
      ++on_face;
      at = k;
    }
  }
  if (on_face == 4 && face.size() == 4) {
    BilinearQuad quad;
    for (int k = 0; k < 4; ++k) quad.corners[k] = mesh->positions[patch.corners[k].index()];
    return quad;
  }
  if (on_face == 1 && added == 3) {
    const int i = loop_index(face, patch.corners[at]);
    Vector3d centroid = Vector3d::Zero();
    for (const VertexId v : face) centroid += mesh->positions[v.index()];
    centroid /= static_cast<double>(face.size());
    return {{position(i), 0.5 * (position(i) + position(i + 1)), centroid,
             0.5 * (position(i - 1) + position(i))}};
  }
  return {corners};
}

}  // namespace meshspline::analysis
