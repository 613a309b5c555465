// OFF, PLY and STL through CGAL's polygon-soup readers. CGAL says only "false" to the caller
// and writes its reason to std::cerr when verbose; the reason is captured and put into the
// InputError together with the line (or byte offset, for binary files) where reading stopped.
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/IO/read_ply_points.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>
#include <sstream>
#include <string_view>

#include "mesh/readers.hpp"
#include "meshspline/error.hpp"

namespace meshspline::mesh {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Polygon = std::vector<std::size_t>;

// Redirects std::cout and std::cerr into strings for its lifetime: CGAL's verbose readers print
// progress to std::cout and reasons to std::cerr. (Both are process-wide streams; the readers are
// not meant to run concurrently with other output.)
class OutputCapture {
 public:
  OutputCapture()
      : old_out_(std::cout.rdbuf(out_.rdbuf())), old_err_(std::cerr.rdbuf(err_.rdbuf())) {}
  ~OutputCapture() {
    std::cout.rdbuf(old_out_);
    std::cerr.rdbuf(old_err_);
  }
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;

  // What was written to std::cerr, its lines joined by "; ".
  std::string errors() const {
    std::istringstream lines(err_.str());
    std::string joined;
    for (std::string line; std::getline(lines, line);) {
      if (line.empty()) continue;
      joined += (joined.empty() ? "" : "; ") + line;
    }
    return joined;
  }

 private:
  std::ostringstream out_;
  std::ostringstream err_;
  std::streambuf* old_out_;
  std::streambuf* old_err_;
};

std::size_t stop_offset(std::istringstream& in, const std::string& text) {
  in.clear();
  std::streamoff pos = in.tellg();
  if (pos < 0) return text.size();
  return std::min(static_cast<std::size_t>(pos), text.size());
}

// The offset of the first byte that text does not hold (NUL, or a control character other than
// white space), or npos.
std::size_t first_binary_byte(const std::string& text) {
  const auto binary = std::find_if(text.begin(), text.end(), [](char c) {
    return c == '\0' || (static_cast<unsigned char>(c) < 0x20 && !std::isspace(c));
  });
  return binary == text.end() ? std::string::npos : static_cast<std::size_t>(binary - text.begin());
}

bool is_binary(const std::string& text) {
  return first_binary_byte(text) != std::string::npos;
}

// A line of the file for a message: in quotes, cut after 60 characters.
std::string quoted(std::string_view line) {
  constexpr std::size_t kQuoted = 60;
  if (line.size() > kQuoted) return "'" + std::string(line.substr(0, kQuoted)) + "...'";
  return "'" + std::string(line) + "'";
}

// CGAL reports no reason, so the message says where reading stopped and quotes that line, or
// that the file ended there.
[[noreturn]] void fail_at(const std::filesystem::path& path, const char* format,
                          const std::string& text, std::size_t offset, const std::string& reason) {
  const std::string prefix = path.string() + ": cannot read " + format + ": ";
  if (!reason.empty()) throw InputError(prefix + reason);
  if (is_binary(text)) {
    throw InputError(prefix +
                     (offset >= text.size()
                          ? "the file ends (byte " + std::to_string(offset) +
                                ") before all the elements its header declares"
                          : "malformed or out-of-range value at byte " + std::to_string(offset)));
  }
  std::size_t last = text.find_last_not_of(" \t\r\n", offset == 0 ? 0 : offset - 1);
  if (last == std::string::npos) last = 0;
  if (text.find_first_not_of(" \t\r\n", offset) == std::string::npos)
    throw InputError(prefix + "the file ends (line " + std::to_string(line_of_offset(text, last)) +
                     ") before all the elements its header declares (truncated?)");
  std::size_t begin = text.rfind('\n', last);
  begin = begin == std::string::npos ? 0 : begin + 1;
  const std::string_view line(text.data() + begin,
                              std::min<std::size_t>(text.find('\n', begin), text.size()) - begin);
  throw InputError(prefix + "line " + std::to_string(line_of_offset(text, last)) + " " +
                   quoted(line) + " has a malformed or out-of-range value");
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

// Binary STL: 80-byte header, uint32 triangle count, 50 bytes per triangle. A file whose size
// fits its count is binary, even when its header starts with "solid".
void check_stl_size(const std::filesystem::path& path, const std::string& text) {
  constexpr std::size_t kHeader = 84;
  constexpr std::size_t kTriangle = 50;
  std::uint32_t count = 0;
  if (text.size() >= kHeader) {
    std::memcpy(&count, text.data() + 80, sizeof count);  // little endian on this platform
    if (text.size() == kHeader + kTriangle * std::size_t{count}) return;
  }
  std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text.compare(first, 5, "solid") == 0 && !is_binary(text)) {
    if (text.find("endsolid") == std::string::npos) {
      throw InputError(path.string() + ":" + std::to_string(line_of_offset(text, text.size())) +
                       ": ASCII STL ends without 'endsolid' (truncated?)");
    }
    return;
  }
  if (text.size() < kHeader) {
    throw InputError(path.string() + ": binary STL is " + std::to_string(text.size()) +
                     " bytes, shorter than its 84-byte header");
  }
  throw InputError(path.string() + ": binary STL header says " + std::to_string(count) +
                   " triangles (" + std::to_string(kHeader + kTriangle * std::size_t{count}) +
                   " bytes), but the file has " + std::to_string(text.size()) +
                   " bytes (room for " + std::to_string((text.size() - kHeader) / kTriangle) +
                   " triangles)");
}

}  // namespace

int line_of_offset(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

namespace {

// The lines that hold OFF data (not blank, not comments) after the keyword; the first holds
// the vertex, face and edge counts. Binary OFF and nOFF (a dimension before the counts) are
// left to CGAL alone.
struct OffLayout {
  std::vector<std::string_view> lines;
  std::vector<int> numbers;  // their 1-based line numbers
  bool text_with_counts = true;
};

OffLayout off_layout(const std::string& text) {
  OffLayout layout;
  bool keyword_seen = false;
  int number = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    std::string_view line(text.data() + begin, end - begin);
    begin = end + 1;
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') continue;
    line.remove_prefix(first);
    if (!keyword_seen) {
      keyword_seen = true;
      // [ST][C][N][4][n]OFF
      const std::string_view keyword = line.substr(0, line.find_first_of(" \t\r"));
      if (keyword.size() >= 3 && keyword.ends_with("OFF") &&
          keyword.find_first_not_of("STCN4n") == keyword.size() - 3) {
        if (keyword.find('n') != std::string_view::npos ||
            line.find("BINARY") != std::string_view::npos)
          layout.text_with_counts = false;
        line.remove_prefix(keyword.size());
        if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
      }
    }
    layout.lines.push_back(line);
    layout.numbers.push_back(number);
  }
  return layout;
}

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  for (std::size_t begin = line.find_first_not_of(" \t\r"); begin != std::string_view::npos;) {
    const std::size_t end = std::min(line.find_first_of(" \t\r", begin), line.size());
    tokens.push_back(line.substr(begin, end - begin));
    begin = line.find_first_not_of(" \t\r", end);
  }
  return tokens;
}

std::optional<long long> whole_number(std::string_view token) {
  long long value = 0;
  const auto [stop, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || stop != token.data() + token.size()) return std::nullopt;
  return value;
}

// The face statements of a text OFF file with counts, and where they are. OFF is whitespace
// separated, so a face may continue on the lines after its own (CGAL reads a face from one line
// only: such faces are joined for it).
struct OffFaces {
  std::vector<std::string> joined;  // one line per face, when some face continues; else empty
  std::vector<std::int32_t> vertex_lines;
  std::vector<std::int32_t> face_lines;
  std::vector<FaceId> continued;
};

// Before CGAL reads an OFF file: its header's counts are whole numbers, not negative, and no
// more than the lines that follow (CGAL reserves memory by them), and each face lists whole
// vertex indices in range (CGAL reads "1.5" as 1).
std::optional<OffFaces> check_off_layout(const std::filesystem::path& path,
                                         const std::string& text) {
  const OffLayout layout = off_layout(text);
  if (!layout.text_with_counts) return std::nullopt;
  const std::string prefix = path.string() + ": cannot read OFF: ";
  if (const std::size_t binary = first_binary_byte(text); binary != std::string::npos) {
    throw InputError(prefix + "line " + std::to_string(line_of_offset(text, binary)) +
                     " holds binary data, but the header does not say OFF BINARY");
  }
  if (layout.lines.empty()) throw InputError(prefix + "no vertex and face counts after 'OFF'");
  const std::string header = "line " + std::to_string(layout.numbers[0]);
  const std::vector<std::string_view> counts = tokens_of(layout.lines[0]);
  const std::optional<long long> vertices =
      counts.size() >= 2 ? whole_number(counts[0]) : std::nullopt;
  const std::optional<long long> faces =
      counts.size() >= 2 ? whole_number(counts[1]) : std::nullopt;
  if (!vertices || !faces)
    throw InputError(prefix + header + " " + quoted(layout.lines[0]) +
                     " does not begin with the vertex and face counts (two whole numbers)");
  if (*vertices < 0 || *faces < 0)
    throw InputError(prefix + header + " declares " + std::to_string(*vertices) + " vertices and " +
                     std::to_string(*faces) + " faces: a count cannot be negative");
  const long long elements = static_cast<long long>(layout.lines.size()) - 1;
  if (*vertices > elements || *faces > elements - *vertices)
    throw InputError(prefix + header + " (the header) declares " + std::to_string(*vertices) +
                     " vertices and " + std::to_string(*faces) + " faces, but the file has only " +
                     std::to_string(elements) + " element lines (truncated?)");
  OffFaces result;
  const auto first_face = static_cast<std::size_t>(1 + *vertices);
  result.vertex_lines.assign(layout.numbers.begin() + 1, layout.numbers.begin() + first_face);
  for (std::size_t at = 1; at < first_face; ++at) {
    const std::vector<std::string_view> coordinates =
        tokens_of(layout.lines[at].substr(0, layout.lines[at].find('#')));
    const auto is_number = [](std::string_view token) {
      double value = 0;
      const auto [stop, error] = std::from_chars(token.data(), token.data() + token.size(), value);
      return (error == std::errc() || error == std::errc::result_out_of_range) &&
             stop == token.data() + token.size();  // the size is checked after reading
    };
    if (coordinates.size() < 3 ||
        !std::all_of(coordinates.begin(), coordinates.begin() + 3, is_number))
      throw InputError(path.string() + ":" + std::to_string(layout.numbers[at]) + ": vertex " +
                       std::to_string(at - 1) + " " + quoted(layout.lines[at]) +
                       " does not begin with its three coordinates");
  }
  std::vector<std::vector<std::string_view>> statements;
  for (std::size_t at = first_face; statements.size() < static_cast<std::size_t>(*faces); ++at) {
    const auto f = static_cast<long long>(statements.size());
    if (at == layout.lines.size())  // faces before it took the lines after their own
      throw InputError(prefix + "the file ends before face " + std::to_string(f) + " of the " +
                       std::to_string(*faces) + " its header declares (faces continued on " +
                       "the next lines took the lines after them)");
    const std::string where = path.string() + ":" + std::to_string(layout.numbers[at]) + ": face " +
                              std::to_string(f) + " ";
    result.face_lines.push_back(layout.numbers[at]);
    std::vector<std::string_view> face =
        tokens_of(layout.lines[at].substr(0, layout.lines[at].find('#')));
    const std::optional<long long> corners = whole_number(face[0]);
    if (!corners || *corners < 0)
      throw InputError(where + "begins with '" + std::string(face[0]) +
                       "', not its number of corners");
    if (static_cast<long long>(face.size()) - 1 < *corners && at + 1 < layout.lines.size())
      result.continued.emplace_back(static_cast<std::size_t>(f));
    while (static_cast<long long>(face.size()) - 1 < *corners && at + 1 < layout.lines.size()) {
      const std::string_view next = layout.lines[++at];
      for (std::string_view token : tokens_of(next.substr(0, next.find('#'))))
        face.push_back(token);
    }
    if (static_cast<long long>(face.size()) - 1 < *corners)
      throw InputError(where + "declares " + std::to_string(*corners) + " corners but lists " +
                       std::to_string(face.size() - 1));
    for (long long c = 1; c <= *corners; ++c) {
      const std::string_view token = face[static_cast<std::size_t>(c)];
      const std::optional<long long> index = whole_number(token);
      if (!index || *index < 0 || *index >= *vertices)
        throw InputError(where + "corner " + std::to_string(c) + " '" + std::string(token) +
                         "' is not a vertex index (a whole number from 0 to " +
                         std::to_string(*vertices - 1) + ")");
    }
    statements.push_back(std::move(face));
  }
  if (result.continued.empty()) return result;
  for (const std::vector<std::string_view>& face : statements) {
    std::string line;
    for (std::string_view token : face) line += (line.empty() ? "" : " ") + std::string(token);
    result.joined.push_back(std::move(line));
  }
  return result;
}

// The text CGAL reads: the file up to its last vertex, then one line per face.
std::string with_joined_faces(const std::string& text, const OffFaces& faces) {
  const OffLayout layout = off_layout(text);
  const std::string_view last = layout.lines[faces.vertex_lines.size()];
  std::string joined =
      text.substr(0, static_cast<std::size_t>(last.data() - text.data()) + last.size());
  for (const std::string& face : faces.joined) joined += "\n" + face;
  return joined + "\n";
}

// CGAL reserves memory by the counts a header declares; running out is an InputError.
template <class Read>
auto within_memory(const std::filesystem::path& path, const char* format, Read read) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    throw InputError(path.string() + ": cannot read " + format +
                     ": out of memory (does the header declare more elements than the file "
                     "holds?)");
  } catch (const std::length_error&) {  // a count beyond any vector's size
    throw InputError(path.string() + ": cannot read " + format +
                     ": a count in the file is larger than any list can be");
  }
}

// Normals given per vertex become the normal of each corner at that vertex.
void attach_vertex_normals(PolygonSoup& soup, const std::vector<Kernel::Vector_3>& normals) {
  if (normals.empty()) return;
  for (const Kernel::Vector_3& n : normals) soup.normals.emplace_back(n.x(), n.y(), n.z());
  soup.corner_normals.resize(soup.faces.size());
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    for (VertexId v : soup.faces[f]) soup.corner_normals[f].push_back(v.value);
  }
}

// Where the PLY header's last line begins: the first line after the signature and format lines
// whose first word is end_header, as CGAL's reader finds it (npos if none). A line such as
// "end_headerx" does not end it, nor does the second line, which CGAL reads as the format.
std::size_t ply_header_end(const std::string& text) {
  int number = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::vector<std::string_view> words =
        tokens_of(std::string_view(text).substr(begin, end - begin));
    if (++number > 2 && !words.empty() && words[0] == "end_header") return begin;
    begin = end + 1;
  }
  return std::string::npos;
}

// CGAL's polygon-soup PLY reader skips vertex normals; its point reader gets them.
std::vector<Kernel::Vector_3> read_ply_normals(const std::filesystem::path& path,
                                               const std::string& text, std::size_t vertices) {
  const std::string header = text.substr(0, ply_header_end(text));
  if (header.find(" nx\n") == std::string::npos && header.find(" nx\r\n") == std::string::npos) {
    return {};
  }
  using PointNormal = std::pair<Point, Kernel::Vector_3>;
  std::vector<PointNormal> read;
  std::istringstream in(text);
  if (!CGAL::IO::read_PLY_with_properties(
          in, std::back_inserter(read),
          CGAL::IO::make_ply_point_reader(CGAL::First_of_pair_property_map<PointNormal>()),
          CGAL::IO::make_ply_normal_reader(CGAL::Second_of_pair_property_map<PointNormal>())) ||
      read.size() != vertices) {
    throw InputError(path.string() +
                     ": cannot read the vertex normals (nx, ny, nz) of the PLY file");
  }
  std::vector<Kernel::Vector_3> normals;
  for (const PointNormal& pn : read) normals.push_back(pn.second);
  return normals;
}

bool is_coordinate(const std::string& property) {
  return property == "x" || property == "y" || property == "z" || property == "nx" ||
         property == "ny" || property == "nz";
}

bool is_floating(const std::string& type) {
  return type == "float" || type == "double" || type == "float32" || type == "float64";
}

// The order of a PLY header's lines, which CGAL's reader trusts (a property before any element
// crashes it): each line a comment, obj_info, format, element NAME COUNT or a property after an
// element; and floating-point vertex coordinates and normals.
void check_ply_header(const std::filesystem::path& path, const std::string& text) {
  std::istringstream header(text.substr(0, ply_header_end(text)));
  std::string line;
  std::getline(header, line);
  bool element = false;
  bool vertex = false;  // within the vertex element
  for (long long number = 2; std::getline(header, line); ++number) {
    std::istringstream words(line);
    std::string keyword, name, count;
    words >> keyword;
    const auto fail = [&](const std::string& what) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": cannot read PLY: " + what);
    };
    if (number == 2 && keyword != "format") {  // CGAL reads the second line as the format
      fail(
          "the second line is the format: 'format ascii 1.0' (or binary_little_endian, "
          "binary_big_endian)");
    } else if (keyword == "element") {
      if (!(words >> name >> count) || count.find_first_not_of("0123456789") != std::string::npos)
        fail("an element line is 'element NAME COUNT'");
      element = true;
      vertex = name == "vertex";
    } else if (keyword == "property") {
      if (!element) fail("a property before any element");
      std::string type, property;
      words >> type >> property;
      // CGAL reads coordinates and normals as float or double only (an integer one crashes it).
      if (vertex && is_coordinate(property) && !is_floating(type))
        fail("vertex property " + property + " is " + type + ": coordinates and normals must be " +
             "float or double");
    } else if (keyword != "comment" && keyword != "obj_info" && keyword != "format" &&
               !keyword.empty()) {
      fail("'" + keyword + "' is no PLY header keyword");
    }
  }
}

}  // namespace

PolygonSoup read_off(const std::filesystem::path& path, const std::string& text) {
  const std::optional<OffFaces> faces = check_off_layout(path, text);
  return within_memory(path, "OFF", [&] {
    std::vector<Point> points;
    std::vector<Polygon> polygons;
    std::vector<Kernel::Vector_3> normals;
    std::istringstream in(faces && !faces->joined.empty() ? with_joined_faces(text, *faces) : text);
    OutputCapture output;
    if (!CGAL::IO::read_OFF(in, points, polygons,
                            CGAL::parameters::verbose(true).vertex_normal_output_iterator(
                                std::back_inserter(normals))))
      fail_at(path, "OFF", text, stop_offset(in, text), "");
    PolygonSoup soup = to_soup(path, points, polygons);
    attach_vertex_normals(soup, normals);
    if (faces) {
      soup.vertex_lines = faces->vertex_lines;
      soup.face_lines = faces->face_lines;
      soup.continued_faces = faces->continued;
    }
    return soup;
  });
}

PolygonSoup read_ply(const std::filesystem::path& path, const std::string& text) {
  if (text.compare(0, 3, "ply") != 0) {
    throw InputError(path.string() + ":1: not a PLY file (the first line is not 'ply')");
  }
  if (ply_header_end(text) == std::string::npos) {
    throw InputError(path.string() + ": PLY header has no 'end_header' line");
  }
  check_ply_header(path, text);
  return within_memory(path, "PLY", [&] {
    std::vector<Point> points;
    std::vector<Polygon> polygons;
    std::istringstream in(text);
    OutputCapture output;
    if (!CGAL::IO::read_PLY(in, points, polygons, CGAL::parameters::verbose(true))) {
      fail_at(path, "PLY", text, stop_offset(in, text), output.errors());
    }
    PolygonSoup soup = to_soup(path, points, polygons);
    attach_vertex_normals(soup, read_ply_normals(path, text, points.size()));
    return soup;
  });
}

PolygonSoup read_stl(const std::filesystem::path& path, const std::string& text) {
  check_stl_size(path, text);
  return within_memory(path, "STL", [&] {
    std::vector<Point> points;
    std::vector<std::array<std::size_t, 3>> triangles;
    std::istringstream in(text);
    OutputCapture output;
    if (!CGAL::IO::read_STL(in, points, triangles, CGAL::parameters::verbose(true))) {
      // CGAL falls back to binary when ASCII parsing fails, so its reason is about that attempt.
      const std::string reason = is_binary(text) ? output.errors()
                                                 : "not valid ASCII STL (a keyword or number is "
                                                   "malformed or missing); as binary: " +
                                                       output.errors();
      fail_at(path, "STL", text, stop_offset(in, text), reason);
    }
    std::vector<Polygon> polygons;
    polygons.reserve(triangles.size());
    for (const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
    return to_soup(path, points, polygons);
  });
}

}  // namespace meshspline::mesh
