#include "meshspline/mesh_soup.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "base/coordinate_limit.hpp"
#include "mesh/extension.hpp"
#include "mesh/readers.hpp"
#include "meshspline/error.hpp"

namespace meshspline {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": error while reading the file");
  return std::move(buffer).str();
}

// What every reader must hand over, whatever its library checked.
void check_soup(const PolygonSoup& soup) {
  const std::string file = soup.source.string();
  if (soup.positions.empty()) throw InputError(file + ": no vertices");
  if (soup.faces.empty()) throw InputError(file + ": no faces");
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    if (!soup.positions[i].allFinite()) {
      throw InputError(file + ": " + describe_vertex(soup, VertexId(i)) +
                       " has a coordinate that is not a finite number");
    }
    if (soup.positions[i].cwiseAbs().maxCoeff() > base::kLargestCoordinate) {
      throw InputError(file + ": " + describe_vertex(soup, VertexId(i)) +
                       " has a coordinate larger in magnitude than 1e150, where squared "
                       "distances overflow (scale the mesh down)");
    }
  }
  for (std::size_t i = 0; i < soup.normals.size(); ++i) {
    if (!soup.normals[i].allFinite()) {
      throw InputError(file + ": normal " + std::to_string(i) +
                       " has a coordinate that is not a finite number");
    }
  }
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const std::vector<VertexId>& face = soup.faces[f];
    if (face.size() < 3) {
      throw InputError(file + ": " + describe_face(soup, FaceId(f)) + " has " +
                       std::to_string(face.size()) + " corners, at least 3 needed");
    }
    for (VertexId v : face) {
      if (!v.valid() || v.index() >= soup.positions.size()) {
        throw InputError(file + ": " + describe_face(soup, FaceId(f)) + " refers to vertex " +
                         std::to_string(v.value) + ", but the file has " +
                         std::to_string(soup.positions.size()) + " vertices");
      }
    }
  }
}

}  // namespace

PolygonSoup read_polygon_soup(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string() + ": no such file");
  }
  std::string text = read_file(path);
  if (text.empty()) throw InputError(path.string() + ": the file is empty");

  const std::string ext = mesh::lower_extension(path);
  PolygonSoup soup;
  if (ext == ".obj") {
    soup = mesh::read_obj(path, text);
  } else if (ext == ".off") {
    soup = mesh::read_off(path, text);
  } else if (ext == ".ply") {
    soup = mesh::read_ply(path, text);
  } else if (ext == ".stl") {
    soup = mesh::read_stl(path, text);
  } else {
    throw InputError(path.string() + ": unknown mesh format '" + ext +
                     "' (expected .obj, .off, .ply or .stl)");
  }
  check_soup(soup);
  return soup;
}

std::string describe_face(const PolygonSoup& soup, FaceId f) {
  std::string s = "face " + std::to_string(f.value);
  if (f.index() < soup.face_lines.size()) {
    s += " (line " + std::to_string(soup.face_lines[f.index()]) + ")";
  }
  return s;
}

std::string describe_vertex(const PolygonSoup& soup, VertexId v) {
  std::string s = "vertex " + std::to_string(v.value);
  if (v.index() < soup.vertex_lines.size()) {
    s += " (line " + std::to_string(soup.vertex_lines[v.index()]) + ")";
  }
  return s;
}

}  // namespace meshspline
