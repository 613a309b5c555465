#pragma once
// Hexahedral meshes in and out through the Gmsh API (libgmsh): it reads Gmsh .msh (v2, v4)
// and legacy VTK unstructured grids, and writes .msh v4.1 with Lagrange hexahedra of any
// order (type 12 = 27 nodes for order 2).
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "hexmesh/hex_mesh.hpp"
#include "hexmesh/lagrange_hex_mesh.hpp"

namespace meshspline::hexmesh {

// Throws InputError naming the file and Gmsh's message when it cannot be read, and naming the
// element when a volume element is not an 8-node hexahedron; surface, line and point
// elements (boundary and physical-group entities) are skipped. The hexes are not checked
// for orientation (require_positive_corners).
HexMesh read_hex_mesh(const std::filesystem::path& path);

// Writes mesh as a .msh 4.1 ASCII file (atomically), nodes numbered from 1 in order, each
// element's nodes in Gmsh's numbering of its Lagrange hexahedron of mesh.order.
void write_gmsh_hex(const std::filesystem::path& path, const LagrangeHexMesh& mesh);

// Gmsh's reference points of the Lagrange hexahedron of the given order, mapped to [0, 1]^3,
// in Gmsh's node numbering (from gmsh::model::mesh::getElementProperties).
std::vector<Eigen::Vector3d> gmsh_hex_nodes(int order);

}  // namespace meshspline::hexmesh
