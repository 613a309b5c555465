// OBJ through tinyobjloader, which keeps each corner's normal index (v//vn, v/vt/vn).
// tinyobjloader reads an unparsable number as 0, drops faces with fewer than three corners,
// counts corners in an unsigned char and resolves a negative index past the start to a
// negative one, all without an error. A light pass over the lines of the file therefore
// records where each v/vn/f statement is and checks its tokens before tinyobjloader parses
// it; the indices tinyobjloader resolves are range-checked afterwards. tinyobjloader's number
// parser is not correctly rounded (it reads 0.6 as 0.6000000000000001), so coordinates are
// taken from std::from_chars of the same tokens, which that pass reads anyway.
#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

#include "mesh/readers.hpp"
#include "meshspline/error.hpp"

namespace meshspline::mesh {
namespace {

struct ObjStatements {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<std::int32_t> vertex_lines;
  std::vector<std::int32_t> normal_lines;
  std::vector<std::int32_t> face_lines;
  std::vector<std::int32_t> face_corner_counts;
};

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::string shorten(std::string_view token) {
  constexpr std::size_t kShown = 24;
  if (token.size() <= kShown) return std::string(token);
  return std::string(token.substr(0, kShown)) + "... (" + std::to_string(token.size()) +
         " characters)";
}

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& what) {
  throw InputError(path.string() + ":" + std::to_string(line) + ": " + what);
}

// The first three numbers of a v or vn statement; all its numbers must be finite.
Eigen::Vector3d read_coordinates(const std::filesystem::path& path, int line,
                                 const std::vector<std::string_view>& tokens, const char* kind) {
  Eigen::Vector3d xyz;
  if (tokens.size() < 4) {
    fail(path, line,
         std::string(kind) + " has " + std::to_string(tokens.size() - 1) +
             " coordinates, expected 3");
  }
  for (std::size_t k = 1; k < tokens.size(); ++k) {
    std::string_view t = tokens[k];
    double value = 0.0;
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range) {
      fail(path, line,
           std::string(kind) + " coordinate " + std::to_string(k) + " '" + shorten(t) +
               "' is out of the range of a double");
    }
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(path, line,
           std::string(kind) + " coordinate " + std::to_string(k) + " '" + shorten(t) +
               "' is not a number");
    }
    if (!std::isfinite(value)) {
      fail(path, line,
           std::string(kind) + " coordinate " + std::to_string(k) + " is " + shorten(t) +
               ", not a finite number");
    }
    if (k <= 3) xyz[static_cast<Eigen::Index>(k - 1)] = value;
  }
  return xyz;
}

// A corner is v, v/vt, v//vn or v/vt/vn; each index a non-zero int (tinyobjloader converts with
// atoi, which accepts anything).
void check_corner(const std::filesystem::path& path, int line, std::size_t k,
                  std::string_view corner) {
  const std::string where = "face corner " + std::to_string(k) + " '" + shorten(corner) + "'";
  std::vector<std::string_view> parts;
  for (std::size_t start = 0; start <= corner.size();) {
    const std::size_t end = std::min(corner.find('/', start), corner.size());
    parts.push_back(corner.substr(start, end - start));
    start = end + 1;
  }
  if (parts.size() > 3 || parts[0].empty() || (parts.size() == 3 && parts[2].empty())) {
    fail(path, line, where + " is not an index (v, v/vt, v//vn or v/vt/vn)");
  }
  for (std::string_view part : parts) {
    if (part.empty()) continue;
    int value = 0;
    auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (ec == std::errc::result_out_of_range) {
      fail(path, line, where + ": index '" + shorten(part) + "' is out of range");
    }
    if (ec != std::errc() || end != part.data() + part.size()) {
      fail(path, line, where + " is not an index (v, v/vt, v//vn or v/vt/vn)");
    }
    if (value == 0) fail(path, line, where + " has index 0; OBJ counts from 1 (or back from -1)");
  }
}

ObjStatements index_statements(const std::filesystem::path& path, const std::string& text) {
  ObjStatements st;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    ++line;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view view(text.data() + pos, end - pos);
    pos = end + 1;
    if (view.find('\0') != std::string_view::npos) fail(path, line, "binary data in a text file");
    std::size_t first = view.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || view[first] == '#') continue;
    if (view.substr(first, 2) != "v " && view.substr(first, 2) != "v\t" &&
        view.substr(first, 3) != "vn " && view.substr(first, 3) != "vn\t" &&
        view.substr(first, 2) != "f " && view.substr(first, 2) != "f\t") {
      continue;
    }
    std::vector<std::string_view> tokens = split_tokens(view);
    if (tokens[0] == "v") {
      st.positions.push_back(read_coordinates(path, line, tokens, "vertex"));
      st.vertex_lines.push_back(line);
    } else if (tokens[0] == "vn") {
      st.normals.push_back(read_coordinates(path, line, tokens, "normal"));
      st.normal_lines.push_back(line);
    } else {
      for (std::size_t k = 1; k < tokens.size(); ++k) check_corner(path, line, k, tokens[k]);
      if (tokens.size() < 4) {
        fail(path, line,
             "face has " + std::to_string(tokens.size() - 1) + " corners, at least 3 needed");
      }
      st.face_lines.push_back(line);
      st.face_corner_counts.push_back(static_cast<std::int32_t>(tokens.size() - 1));
    }
  }
  return st;
}

}  // namespace

PolygonSoup read_obj(const std::filesystem::path& path, const std::string& text) {
  ObjStatements st = index_statements(path, text);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(text);
  std::istringstream mtl_empty;  // materials are not used
  tinyobj::MaterialStreamReader mtl_reader(mtl_empty);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl_reader,
                        /*triangulate=*/false)) {
    std::string message = err.empty() ? std::string("tinyobjloader could not parse it") : err;
    while (!message.empty() && (message.back() == '\n' || message.back() == '.'))
      message.pop_back();
    throw InputError(path.string() + ": " + message);
  }

  PolygonSoup soup;
  soup.source = path;
  std::size_t nv = attrib.vertices.size() / 3;
  std::size_t nn = attrib.normals.size() / 3;
  if (nv != st.vertex_lines.size() || nn != st.normal_lines.size()) {
    throw InputError(path.string() + ": tinyobjloader read " + std::to_string(nv) +
                     " vertices and " + std::to_string(nn) + " normals, the file has " +
                     std::to_string(st.vertex_lines.size()) + " and " +
                     std::to_string(st.normal_lines.size()));
  }
  soup.positions = std::move(st.positions);
  soup.normals = std::move(st.normals);
  soup.vertex_lines = std::move(st.vertex_lines);
  soup.face_lines = std::move(st.face_lines);

  bool any_normal = false;
  std::size_t face = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t corner = 0;
    for (unsigned char count : shape.mesh.num_face_vertices) {
      if (face >= soup.face_lines.size() ||
          static_cast<int>(count) != st.face_corner_counts[face] % 256) {
        throw InputError(path.string() + ": tinyobjloader's faces do not match the file's");
      }
      int line = soup.face_lines[face];
      if (st.face_corner_counts[face] != count) {
        fail(path, line,
             "face has " + std::to_string(st.face_corner_counts[face]) +
                 " corners; tinyobjloader reads at most 255");
      }
      std::vector<VertexId> vertices(count);
      std::vector<std::int32_t> normals(count, -1);
      for (int k = 0; k < count; ++k, ++corner) {
        const tinyobj::index_t& idx = shape.mesh.indices[corner];
        if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= nv) {
          fail(path, line,
               "face corner " + std::to_string(k + 1) + " refers to vertex " +
                   (idx.vertex_index < 0 ? "before the first one"
                                         : std::to_string(idx.vertex_index + 1)) +
                   ", but " + std::to_string(nv) + " vertices are defined");
        }
        const bool dangling =
            idx.normal_index < -1 ||
            (idx.normal_index >= 0 && static_cast<std::size_t>(idx.normal_index) >= nn);
        if (dangling && soup.dangling_normal_corners++ == 0) {
          soup.dangling_normal =
              path.string() + ":" + std::to_string(line) + ": face corner " +
              std::to_string(k + 1) + " refers to " +
              (idx.normal_index < -1 ? std::string("a normal before the first")
                                     : "normal " + std::to_string(idx.normal_index + 1) + ", but " +
                                           std::to_string(nn) + " normals are defined");
        }
        vertices[k] = VertexId(idx.vertex_index);
        normals[k] = dangling ? -1 : idx.normal_index;
        any_normal = any_normal || normals[k] >= 0;
      }
      soup.faces.push_back(std::move(vertices));
      soup.corner_normals.push_back(std::move(normals));
      ++face;
    }
  }
  if (face != soup.face_lines.size()) {
    throw InputError(path.string() + ": tinyobjloader read " + std::to_string(face) +
                     " faces, the file has " + std::to_string(soup.face_lines.size()));
  }
  if (!any_normal) soup.corner_normals.clear();
  return soup;
}

}  // namespace meshspline::mesh
