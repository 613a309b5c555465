// OFF, PLY and STL through CGAL's polygon-soup readers. CGAL says only "false" to the caller
// and writes its reason to std::cerr when verbose; the reason is captured and put into the
// InputError together with the line (or byte offset, for binary files) where reading stopped.
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <sstream>

#include "mesh/readers.hpp"
#include "meshspline/error.hpp"

namespace meshspline::mesh {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Polygon = std::vector<std::size_t>;

// Redirects std::cerr into a string for its lifetime.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(captured_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;

  std::string first_line() const {
    std::string s = captured_.str();
    s = s.substr(0, s.find('\n'));
    return s;
  }

 private:
  std::ostringstream captured_;
  std::streambuf* old_;
};

std::size_t stop_offset(std::istringstream& in, const std::string& text) {
  in.clear();
  std::streamoff pos = in.tellg();
  if (pos < 0) return text.size();
  return std::min(static_cast<std::size_t>(pos), text.size());
}

bool is_binary(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    return c == '\0' || (static_cast<unsigned char>(c) < 0x20 && !std::isspace(c));
  });
}

[[noreturn]] void fail_at(const std::filesystem::path& path, const char* format,
                          const std::string& text, std::size_t offset, const std::string& reason) {
  std::string where = is_binary(text) ? "byte " + std::to_string(offset)
                                      : "line " + std::to_string(line_of_offset(text, offset));
  throw InputError(path.string() + ": cannot read " + format + " (stopped at " + where +
                   "): " + (reason.empty() ? "malformed or out-of-range value" : reason));
}

PolygonSoup to_soup(const std::filesystem::path& path, const std::vector<Point>& points,
                    const std::vector<Polygon>& polygons) {
  PolygonSoup soup;
  soup.source = path;
  soup.positions.reserve(points.size());
  for (const Point& p : points) soup.positions.emplace_back(p.x(), p.y(), p.z());
  soup.faces.reserve(polygons.size());
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    std::vector<VertexId> face;
    face.reserve(polygons[f].size());
    for (std::size_t v : polygons[f]) {
      if (v >= points.size()) {
        throw InputError(path.string() + ": face " + std::to_string(f) + " refers to vertex " +
                         std::to_string(v) + ", but the file has " + std::to_string(points.size()) +
                         " vertices");
      }
      face.emplace_back(v);
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

// Binary STL: 80-byte header, uint32 triangle count, 50 bytes per triangle.
void check_binary_stl_size(const std::filesystem::path& path, const std::string& text) {
  constexpr std::size_t kHeader = 84;
  constexpr std::size_t kTriangle = 50;
  std::size_t first = text.find_first_not_of(" \t\r\n");
  bool says_ascii = first != std::string::npos && text.compare(first, 5, "solid") == 0;
  if (text.size() < kHeader) {
    if (says_ascii) return;
    throw InputError(path.string() + ": binary STL is " + std::to_string(text.size()) +
                     " bytes, shorter than its 84-byte header");
  }
  std::uint32_t count = 0;
  std::memcpy(&count, text.data() + 80, sizeof count);  // little endian on this platform
  std::size_t expected = kHeader + kTriangle * std::size_t{count};
  if (expected == text.size() || says_ascii) return;
  throw InputError(path.string() + ": binary STL header says " + std::to_string(count) +
                   " triangles (" + std::to_string(expected) + " bytes), but the file has " +
                   std::to_string(text.size()) + " bytes (room for " +
                   std::to_string((text.size() - kHeader) / kTriangle) + " triangles)");
}

}  // namespace

int line_of_offset(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

PolygonSoup read_off(const std::filesystem::path& path, const std::string& text) {
  std::vector<Point> points;
  std::vector<Polygon> polygons;
  std::vector<Kernel::Vector_3> normals;
  std::istringstream in(text);
  CerrCapture cerr;
  bool ok = CGAL::IO::read_OFF(
      in, points, polygons,
      CGAL::parameters::verbose(true).vertex_normal_output_iterator(std::back_inserter(normals)));
  if (!ok) fail_at(path, "OFF", text, stop_offset(in, text), cerr.first_line());
  PolygonSoup soup = to_soup(path, points, polygons);
  if (!normals.empty()) {
    for (const Kernel::Vector_3& n : normals) soup.normals.emplace_back(n.x(), n.y(), n.z());
    soup.corner_normals.resize(soup.faces.size());
    for (std::size_t f = 0; f < soup.faces.size(); ++f) {
      for (VertexId v : soup.faces[f]) soup.corner_normals[f].push_back(v.value);
    }
  }
  return soup;
}

PolygonSoup read_ply(const std::filesystem::path& path, const std::string& text) {
  std::vector<Point> points;
  std::vector<Polygon> polygons;
  std::istringstream in(text);
  CerrCapture cerr;
  if (!CGAL::IO::read_PLY(in, points, polygons, CGAL::parameters::verbose(true))) {
    fail_at(path, "PLY", text, stop_offset(in, text), cerr.first_line());
  }
  return to_soup(path, points, polygons);
}

PolygonSoup read_stl(const std::filesystem::path& path, const std::string& text) {
  check_binary_stl_size(path, text);
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::istringstream in(text);
  CerrCapture cerr;
  if (!CGAL::IO::read_STL(in, points, triangles, CGAL::parameters::verbose(true))) {
    fail_at(path, "STL", text, stop_offset(in, text), cerr.first_line());
  }
  std::vector<Polygon> polygons;
  polygons.reserve(triangles.size());
  for (const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
  return to_soup(path, points, polygons);
}

}  // namespace meshspline::mesh
