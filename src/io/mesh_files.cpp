#include "io/mesh_files.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <array>
#include <charconv>
#include <ostream>
#include <sstream>

#include "meshspline/error.hpp"

namespace meshspline::io {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

// Shortest decimal that reads back as the same double.
void put(std::ostream& out, double value) {
  std::array<char, 32> text;
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  out.write(text.data(), end - text.data());
}

void put_line(std::ostream& out, const char* keyword, const Eigen::Vector3d& v) {
  out << keyword;
  for (int c = 0; c < 3; ++c) {
    out << ' ';
    put(out, v[c]);
  }
  out << '\n';
}

void put_comment(std::ostream& out, const std::string& prefix, const std::string& comment) {
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << prefix << line << '\n';
}

}  // namespace

void write_obj(std::ostream& out, const Tessellation& mesh, const std::string& comment) {
  put_comment(out, "# ", comment);
  for (const Eigen::Vector3d& p : mesh.positions) put_line(out, "v", p);
  for (const Eigen::Vector3d& n : mesh.normals) put_line(out, "vn", n);
  for (const std::array<int, 3>& t : mesh.triangles)
    out << "f " << t[0] + 1 << "//" << t[0] + 1 << ' ' << t[1] + 1 << "//" << t[1] + 1 << ' '
        << t[2] + 1 << "//" << t[2] + 1 << '\n';
}

void write_ply(std::ostream& out, const Tessellation& mesh, const std::string& comment,
               bool binary) {
  SurfaceMesh sm;
  auto normal = sm.add_property_map<SurfaceMesh::Vertex_index, Kernel::Vector_3>("v:normal").first;
  auto k1 = sm.add_property_map<SurfaceMesh::Vertex_index, float>("v:k1").first;
  auto k2 = sm.add_property_map<SurfaceMesh::Vertex_index, float>("v:k2").first;
  auto mean = sm.add_property_map<SurfaceMesh::Vertex_index, float>("v:mean").first;
  auto gauss = sm.add_property_map<SurfaceMesh::Vertex_index, float>("v:gauss").first;
  std::vector<SurfaceMesh::Vertex_index> vertices;
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    const Eigen::Vector3d& p = mesh.positions[k];
    const Eigen::Vector3d& n = mesh.normals[k];
    const VertexCurvature& c = mesh.curvatures[k];
    const SurfaceMesh::Vertex_index v = sm.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z()));
    normal[v] = Kernel::Vector_3(n.x(), n.y(), n.z());
    k1[v] = static_cast<float>(c.k1);
    k2[v] = static_cast<float>(c.k2);
    mean[v] = static_cast<float>(c.mean);
    gauss[v] = static_cast<float>(c.gauss);
    vertices.push_back(v);
  }
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::array<int, 3>& t = mesh.triangles[f];
    if (sm.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == SurfaceMesh::null_face())
      throw InputError("PLY export: triangle " + std::to_string(f) +
                       " makes the tessellation non-manifold (overlapping patches?)");
  }
  CGAL::IO::set_mode(out, binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
  if (!CGAL::IO::write_PLY(out, sm, comment, CGAL::parameters::stream_precision(17)))
    throw InputError("PLY export failed");
}

}  // namespace meshspline::io
