// OFF and PLY through CGAL's polygon-soup writers; OBJ here, since CGAL's OBJ writer leaves out
// normals and OBJ gives them per face corner (f v//vn).
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Simple_cartesian.h>

#include <ostream>

#include "base/atomic_file.hpp"
#include "base/decimal.hpp"
#include "mesh/extension.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;

// Every double read back exactly (CGAL writes with the stream's precision).
constexpr int kRoundTripDigits = 17;

void put_vector(std::ostream& out, const char* keyword, const Eigen::Vector3d& v) {
  out << keyword << ' ' << base::decimal(v.x()) << ' ' << base::decimal(v.y()) << ' '
      << base::decimal(v.z()) << '\n';
}

void write_obj(std::ostream& out, const PolygonSoup& soup) {
  for (const Eigen::Vector3d& p : soup.positions) put_vector(out, "v", p);
  for (const Eigen::Vector3d& n : soup.normals) put_vector(out, "vn", n);
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    out << 'f';
    for (std::size_t k = 0; k < soup.faces[f].size(); ++k) {
      out << ' ' << soup.faces[f][k].value + 1;
      const std::int32_t n = soup.corner_normals.empty() ? -1 : soup.corner_normals[f][k];
      if (n >= 0) out << "//" << n + 1;
    }
    out << '\n';
  }
}

bool write_with_cgal(std::ostream& out, const PolygonSoup& soup, const std::string& ext) {
  std::vector<Point> points;
  for (const Eigen::Vector3d& p : soup.positions) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  for (const std::vector<VertexId>& face : soup.faces) {
    polygons.emplace_back();
    for (VertexId v : face) polygons.back().push_back(v.index());
  }
  const auto precision = CGAL::parameters::stream_precision(kRoundTripDigits);
  return ext == ".off" ? CGAL::IO::write_OFF(out, points, polygons, precision)
                       : CGAL::IO::write_PLY(out, points, polygons, precision);
}

}  // namespace

bool writes_normals(const std::filesystem::path& path) {
  return mesh::lower_extension(path) == ".obj";
}

void require_mesh_output_path(const std::filesystem::path& path) {
  const std::string ext = mesh::lower_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply")
    throw InputError(path.string() + ": cannot write a mesh as '" + ext +
                     "' (expected .obj, .off or .ply)");
  base::require_output_folder(path);
}

void write_polygon_soup(const PolygonSoup& soup, const std::filesystem::path& path) {
  require_mesh_output_path(path);
  const std::string ext = mesh::lower_extension(path);
  base::write_file_atomically(path, [&](std::ostream& out) {
    if (ext == ".obj") {
      write_obj(out, soup);
    } else if (!write_with_cgal(out, soup, ext)) {
      throw InputError(path.string() + ": CGAL could not write the mesh");
    }
    if (!out) throw InputError(path.string() + ": writing the mesh failed");
  });
}

}  // namespace meshspline
