#pragma once
// What a mesh file holds before any connectivity is built: positions, faces as vertex-index
// lists, and the normals the file gives per face corner. Validation (mesh_report.hpp) and
// PolyMesh construction (mesh.hpp) both start from here.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "meshspline/ids.hpp"

namespace meshspline {

struct PolygonSoup {
  std::filesystem::path source;  // file it was read from (for messages); may be empty
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::vector<VertexId>> faces;
  // Normals listed in the file and, per face corner, the index of the corner's normal in
  // `normals` (-1 where the corner has none). corner_normals is empty or parallel to faces.
  std::vector<Eigen::Vector3d> normals;
  std::vector<std::vector<std::int32_t>> corner_normals;
  // Face corners that name a normal the file does not define (an OBJ `f 1//1 2//2 3//3` without
  // `vn` lines): their corner_normals entry is -1. dangling_normal says where the first is
  // ("FILE:LINE: face corner 1 refers to normal 1, but 0 normals are defined"), for
  // NormalPolicy::kFile's error (mesh_normals.hpp).
  std::size_t dangling_normal_corners = 0;
  std::string dangling_normal;
  // File line of each vertex and face statement (OBJ, OFF), empty when the format has none.
  std::vector<std::int32_t> vertex_lines;
  std::vector<std::int32_t> face_lines;
  // OFF faces whose corners continue on the lines after their own (legal: OFF is whitespace
  // separated), reported by `meshspline info`.
  std::vector<FaceId> continued_faces;
};

// Reads OBJ (tinyobjloader), OFF, PLY (ascii and binary) and STL (CGAL), chosen by the file
// extension. Throws InputError naming the file and the line or element that is wrong when the
// file cannot be read, a face's vertex index is out of range, a face has fewer than 3 corners, or
// a coordinate or normal is not a finite number. A normal index out of range is not an error
// here (PolygonSoup::dangling_normal_corners).
PolygonSoup read_polygon_soup(const std::filesystem::path& path);

// Writes the soup, chosen by the extension of path: .obj (with the file's normals, per corner:
// f v//vn), .off or .ply (ascii, CGAL's polygon-soup writers: positions and faces only).
// Coordinates are written as the shortest decimal that reads back as the same double. The file
// is written to a temporary name and renamed (no partial file on failure). Throws InputError
// naming the file for another extension, a missing folder or a failed write.
void write_polygon_soup(const PolygonSoup& soup, const std::filesystem::path& path);

// Throws the InputError write_polygon_soup throws for path's extension or folder, so that a
// command can refuse its output path before it reads anything.
void require_mesh_output_path(const std::filesystem::path& path);

// Whether write_polygon_soup keeps the soup's normals in a file of path's extension (OBJ only).
bool writes_normals(const std::filesystem::path& path);

// "face 12 (line 40)" / "vertex 3": names an element of the soup for messages.
std::string describe_face(const PolygonSoup& soup, FaceId f);
std::string describe_vertex(const PolygonSoup& soup, VertexId v);

}  // namespace meshspline
