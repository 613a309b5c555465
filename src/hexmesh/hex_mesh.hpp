#pragma once
// A linear (8-node) hexahedral mesh as read from a file, and its orientation check.
// Vertex order of a hexahedron (Gmsh and VTK agree): 0-3 counter-clockwise around the face
// zeta = 0 seen from zeta = 1, 4-7 above them; corner (a, b, c) of the reference cube [0, 1]^3
// is vertex kHexCorner[a + 2 b + 4 c].
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace meshspline::hexmesh {

inline constexpr std::array<int, 8> kHexCorner = {0, 1, 3, 2, 4, 5, 7, 6};

struct HexMesh {
  std::filesystem::path source;  // for messages; may be empty
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 8>> hexes;  // node indices, in the order above
  std::vector<std::size_t> element_tags;  // the file's number of each hex (for messages)
};

// "element 12 (file tag 40)": names a hex of the mesh for messages.
std::string describe_hex(const HexMesh& mesh, std::size_t hex);

// InputError naming the first hex and corner where the trilinear map's Jacobian determinant
// is not positive (an inverted or degenerate element), or a node index out of range.
void require_positive_corners(const HexMesh& mesh);

}  // namespace meshspline::hexmesh
