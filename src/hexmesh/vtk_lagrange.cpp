#include "hexmesh/vtk_lagrange.hpp"

#include <iomanip>
#include <ostream>

#include "base/atomic_file.hpp"
#include "meshspline/error.hpp"

namespace meshspline::hexmesh {
namespace {

// vtkHigherOrderHexahedron::PointIndexFromIJK for equal orders p in all directions.
std::size_t vtk_index(int p, int i, int j, int k) {
  const bool ib = i == 0 || i == p;
  const bool jb = j == 0 || j == p;
  const bool kb = k == 0 || k == p;
  const int on_boundary = int{ib} + int{jb} + int{kb};
  const int n = p - 1;  // interior nodes per edge
  if (on_boundary == 3)
    return static_cast<std::size_t>((i ? (j ? 2 : 1) : (j ? 3 : 0)) + (k ? 4 : 0));
  int offset = 8;
  if (on_boundary == 2) {
    if (!ib) return static_cast<std::size_t>((i - 1) + (j ? 2 * n : 0) + (k ? 4 * n : 0) + offset);
    if (!jb) return static_cast<std::size_t>((j - 1) + (i ? n : 3 * n) + (k ? 4 * n : 0) + offset);
    offset += 8 * n;
    return static_cast<std::size_t>((k - 1) + n * (i ? (j ? 2 : 1) : (j ? 3 : 0)) + offset);
  }
  offset += 12 * n;
  if (on_boundary == 1) {
    if (ib) return static_cast<std::size_t>((j - 1) + n * (k - 1) + (i ? n * n : 0) + offset);
    offset += 2 * n * n;
    if (jb) return static_cast<std::size_t>((i - 1) + n * (k - 1) + (j ? n * n : 0) + offset);
    offset += 2 * n * n;
    return static_cast<std::size_t>((i - 1) + n * (j - 1) + (k ? n * n : 0) + offset);
  }
  offset += 6 * n * n;
  return static_cast<std::size_t>(offset + (i - 1) + n * ((j - 1) + n * (k - 1)));
}

void write_points(std::ostream& out, const LagrangeHexMesh& mesh) {
  for (const Eigen::Vector3d& x : mesh.nodes) out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
}

void write_connectivity(std::ostream& out, const LagrangeHexMesh& mesh, bool with_count) {
  const std::vector<std::size_t> points = vtk_lagrange_hex_points(mesh.order);
  for (const std::vector<std::size_t>& element : mesh.elements) {
    if (with_count) out << points.size() << ' ';
    for (std::size_t n = 0; n < points.size(); ++n) out << (n ? " " : "") << element[points[n]];
    out << '\n';
  }
}

void write_vtu(std::ostream& out, const LagrangeHexMesh& mesh) {
  const std::size_t per_cell = vtk_lagrange_hex_points(mesh.order).size();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << mesh.nodes.size()
      << "\" NumberOfCells=\"" << mesh.elements.size() << "\">\n"
      << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  write_points(out, mesh);
  out << "</DataArray>\n</Points>\n<Cells>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  write_connectivity(out, mesh, false);
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t e = 1; e <= mesh.elements.size(); ++e) out << e * per_cell << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) out << kVtkLagrangeHexahedron << '\n';
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

void write_legacy_vtk(std::ostream& out, const LagrangeHexMesh& mesh) {
  const std::size_t per_cell = vtk_lagrange_hex_points(mesh.order).size();
  out << "# vtk DataFile Version 4.2\nmeshspline hex order " << mesh.order
      << "\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << mesh.nodes.size() << " double\n";
  write_points(out, mesh);
  out << "CELLS " << mesh.elements.size() << ' ' << mesh.elements.size() * (per_cell + 1) << '\n';
  write_connectivity(out, mesh, true);
  out << "CELL_TYPES " << mesh.elements.size() << '\n';
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) out << kVtkLagrangeHexahedron << '\n';
}

}  // namespace

std::vector<std::size_t> vtk_lagrange_hex_points(int order) {
  std::vector<std::size_t> points(lattice_index(order, order, order, order) + 1);
  for (int k = 0; k <= order; ++k) {
    for (int j = 0; j <= order; ++j) {
      for (int i = 0; i <= order; ++i)
        points[vtk_index(order, i, j, k)] = lattice_index(order, i, j, k);
    }
  }
  return points;
}

void write_vtk_lagrange_hex(const std::filesystem::path& path, const LagrangeHexMesh& mesh) {
  const std::filesystem::path extension = path.extension();
  if (extension != ".vtu" && extension != ".vtk") {
    throw InputError(path.string() + ": VTK output must be .vtu or .vtk");
  }
  base::write_file_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    if (extension == ".vtu") {
      write_vtu(out, mesh);
    } else {
      write_legacy_vtk(out, mesh);
    }
  });
}

}  // namespace meshspline::hexmesh
