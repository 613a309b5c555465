#pragma once
// One reader per file format; read_polygon_soup (mesh_soup.cpp) picks one by extension and
// checks what every format shares (indices in range, finite coordinates, >= 3 corners).
#include <filesystem>
#include <string>

#include "meshspline/mesh_soup.hpp"

namespace meshspline::mesh {

PolygonSoup read_obj(const std::filesystem::path& path, const std::string& text);
PolygonSoup read_off(const std::filesystem::path& path, const std::string& text);
PolygonSoup read_ply(const std::filesystem::path& path, const std::string& text);
PolygonSoup read_stl(const std::filesystem::path& path, const std::string& text);

// 1-based line of the byte at offset in text.
int line_of_offset(const std::string& text, std::size_t offset);

}  // namespace meshspline::mesh
