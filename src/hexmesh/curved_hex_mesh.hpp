#pragma once
// Seed 001 Sec. 3.3: a hex mesh curved to the G1 biquartic surface through its boundary.
// Boundary quads become biquartic patches (build_biquartic on the boundary surface), edges of
// the boundary become its cubic curves, and every hex (also one that only touches the boundary
// along an edge) becomes the transfinite map of its faces and edges (transfinite_hex.hpp);
// everything else stays straight.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "biquartic/biquartic_build.hpp"
#include "hexmesh/hex_boundary.hpp"
#include "hexmesh/hex_mesh.hpp"
#include "hexmesh/transfinite_hex.hpp"

namespace meshspline::hexmesh {

struct CurvedHexMesh {
  HexBoundary boundary;
  biquartic::BiquarticBuild surface;     // patch i on boundary face i
  std::vector<TransfiniteHex> elements;  // per hex
};

// Corner points of hex h, at the indices of TransfiniteHex::corners.
std::array<Eigen::Vector3d, 8> hex_corners(const HexMesh& mesh, std::size_t h);

// The straight-sided (trilinear) elements of the mesh.
std::vector<TransfiniteHex> straight_hexes(const HexMesh& mesh);

// Normals of a sphere about center at the vertices of a surface: (x - center) / |x - center|.
std::vector<Eigen::Vector3d> radial_normals(const PolyMesh& surface, const Eigen::Vector3d& center);

// surface_normals: unit, one per vertex of boundary.surface (estimated_vertex_normals, or
// the true surface's). Throws the InputErrors of build_biquartic.
CurvedHexMesh curve_hex_mesh(const HexMesh& mesh, HexBoundary boundary,
                             std::span<const Eigen::Vector3d> surface_normals);

}  // namespace meshspline::hexmesh
