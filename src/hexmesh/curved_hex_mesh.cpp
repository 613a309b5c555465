#include "hexmesh/curved_hex_mesh.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace meshspline::hexmesh {
namespace {

// The halfedge from a to b of the surface, invalid if a and b share no edge.
HalfedgeId surface_halfedge(const PolyMesh& surface, VertexId a, VertexId b) {
  for (HalfedgeId h : surface.outgoing(a)) {
    if (surface.head(h) == b) return h;
  }
  return {};
}

// Patch corner k sits at (u, v) = (0,0), (1,0), (1,1), (0,1) (patch_set.hpp).
Eigen::Vector2d patch_corner(int k) {
  return {k == 1 || k == 2 ? 1.0 : 0.0, k >= 2 ? 1.0 : 0.0};
}

// The affine map of the unit square taking the hex face's corner m (at (s, t) of
// hex_face_corners, at surface vertex face_vertices[m]) to the patch corner at the same vertex;
// patch corner k is at corner k of surface face f (biquartic_build.hpp).
Eigen::Matrix<double, 2, 3> face_to_patch(const PolyMesh& surface, FaceId f,
                                          const std::array<VertexId, 4>& face_vertices) {
  const std::vector<HalfedgeId> corners = surface.face_halfedges(f);
  std::array<Eigen::Vector2d, 4> uv;
  for (std::size_t m = 0; m < 4; ++m) {
    const auto k = std::find_if(corners.begin(), corners.end(),
                                [&](HalfedgeId h) { return surface.tail(h) == face_vertices[m]; });
    if (k == corners.end()) throw std::logic_error("hex face and boundary quad do not match");
    uv[m] = patch_corner(static_cast<int>(k - corners.begin()));
  }
  Eigen::Matrix<double, 2, 3> affine;
  affine << uv[1] - uv[0], uv[3] - uv[0], uv[0];
  return affine;
}

}  // namespace

std::array<Eigen::Vector3d, 8> hex_corners(const HexMesh& mesh, std::size_t h) {
  std::array<Eigen::Vector3d, 8> corners;
  for (std::size_t c = 0; c < 8; ++c) {
    corners[c] = mesh.nodes[static_cast<std::size_t>(
        mesh.hexes[h][static_cast<std::size_t>(kHexCorner[c])])];
  }
  return corners;
}

std::vector<Eigen::Vector3d> radial_normals(const PolyMesh& surface,
                                            const Eigen::Vector3d& center) {
  std::vector<Eigen::Vector3d> normals;
  for (const Eigen::Vector3d& x : surface.positions()) normals.push_back((x - center).normalized());
  return normals;
}

std::vector<TransfiniteHex> straight_hexes(const HexMesh& mesh) {
  std::vector<TransfiniteHex> hexes;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    hexes.push_back(straight_hex(hex_corners(mesh, h)));
  return hexes;
}

CurvedHexMesh curve_hex_mesh(const HexMesh& mesh, HexBoundary boundary,
                             std::span<const Eigen::Vector3d> surface_normals) {
  biquartic::BiquarticBuild patches = biquartic::build_biquartic(boundary.surface, surface_normals);
  CurvedHexMesh curved{std::move(boundary), std::move(patches), straight_hexes(mesh)};
  const PolyMesh& surface = curved.boundary.surface;
  const auto surface_vertex = [&](std::size_t h, int c) {
    return VertexId(curved.boundary.surface_vertex[static_cast<std::size_t>(
        mesh.hexes[h][static_cast<std::size_t>(kHexCorner[static_cast<std::size_t>(c)])])]);
  };
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    TransfiniteHex& hex = curved.elements[h];
    for (int d = 0; d < 3; ++d) {
      for (int c = 0; c < 8; ++c) {
        if ((c >> d) & 1) continue;
        const VertexId a = surface_vertex(h, c);
        const VertexId b = surface_vertex(h, c | (1 << d));
        if (!a.valid() || !b.valid()) continue;
        const HalfedgeId edge = surface_halfedge(surface, a, b);
        if (edge.valid()) {
          hex.edges[static_cast<std::size_t>(edge_index(d, c))] =
              biquartic::oriented(curved.surface.net, surface, edge).curve;
        }
      }
    }
  }
  for (std::size_t f = 0; f < curved.boundary.source.size(); ++f) {
    const HexFace& face = curved.boundary.source[f];
    std::array<VertexId, 4> face_vertices;
    const std::array<int, 4> corners = hex_face_corners(face.face);
    for (std::size_t m = 0; m < 4; ++m) face_vertices[m] = surface_vertex(face.hex, corners[m]);
    curved.elements[face.hex].faces[static_cast<std::size_t>(face.face)] =
        FacePatch{curved.surface.patches.patches[f].surface,
                  face_to_patch(surface, FaceId(f), face_vertices)};
  }
  return curved;
}

}  // namespace meshspline::hexmesh
