#pragma once
// VTK Lagrange hexahedra (cell type 72, VTK_LAGRANGE_HEXAHEDRON), ASCII: an XML unstructured
// grid (.vtu) or a legacy file (.vtk, version 4.2). Points in VTK's numbering of the cell
// (vtkHigherOrderHexahedron::PointIndexFromIJK): 8 vertices, then the interior nodes of the
// edges (0-1, 1-2, 3-2, 0-3, 4-5, 5-6, 7-6, 4-7, 0-4, 1-5, 2-6, 3-7), of the faces (x = 0,
// x = 1, y = 0, y = 1, z = 0, z = 1, each in increasing lattice order), and of the body.
#include <filesystem>
#include <vector>

#include "hexmesh/lagrange_hex_mesh.hpp"

namespace meshspline::hexmesh {

inline constexpr int kVtkLagrangeHexahedron = 72;

// The lattice index (lagrange_hex_mesh.hpp) of VTK point n of the cell, n = 0..(order+1)^3-1.
std::vector<std::size_t> vtk_lagrange_hex_points(int order);

// Format by extension: .vtu or .vtk; throws InputError for another. Written atomically.
void write_vtk_lagrange_hex(const std::filesystem::path& path, const LagrangeHexMesh& mesh);

}  // namespace meshspline::hexmesh
