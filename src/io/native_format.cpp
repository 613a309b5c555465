#include "io/native_format.hpp"

#include <cstdint>
#include <istream>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <utility>

#include "meshspline/error.hpp"

namespace meshspline::io {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::array<const char*, 4> kSideNames = {"south", "east", "north", "west"};

// Highest degree accepted on reading (the spline layer's own limit is lower); keeps
// count + degree + 1 far from int overflow.
constexpr std::int64_t kMaxDegree = 64;

template <class Tag>
Json id_to_json(Id<Tag> id) {
  return id.valid() ? Json(id.value) : Json(nullptr);
}

std::string side_name(PatchSide side) {
  return kSideNames[static_cast<std::size_t>(side)];
}

Json patch_to_json(const Patch& patch, std::size_t index) {
  const BSplineSurface& s = patch.surface;
  if (s.control_points().empty())
    throw InputError("cannot write the native format: patch " + std::to_string(index) +
                     " has no surface");
  Json points = Json::array();
  for (const Eigen::Vector3d& p : s.control_points())
    for (int c = 0; c < 3; ++c) points.push_back(p[c]);
  Json corners = Json::array();
  for (VertexId v : patch.corners) corners.push_back(id_to_json(v));
  Json edges = Json::array();
  for (EdgeId e : patch.edges) edges.push_back(id_to_json(e));
  return Json{{"degree_u", s.degree_u()}, {"degree_v", s.degree_v()},
              {"knots_u", s.knots_u()},   {"knots_v", s.knots_v()},
              {"count_u", s.count_u()},   {"count_v", s.count_v()},
              {"control_points", points}, {"face", id_to_json(patch.face)},
              {"corners", corners},       {"edges", edges}};
}

Json boundary_to_json(const PatchBoundary& b) {
  return Json{{"patch", b.patch.value}, {"side", side_name(b.side)}};
}

// A JSON value together with its JSON pointer, so that every error names where it is.
class Node {
 public:
  Node(const Json& value, std::string pointer, const std::string& file)
      : value_(value), pointer_(std::move(pointer)), file_(file) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file_ + ": " + (pointer_.empty() ? "/" : pointer_) + ": " + problem);
  }

  Node field(const std::string& key) const {
    if (!value_.is_object()) fail("expected an object");
    auto it = value_.find(key);
    if (it == value_.end()) fail("missing field '" + key + "'");
    return Node(*it, pointer_ + "/" + key, file_);
  }
  Node element(std::size_t i) const {
    return Node(value_[i], pointer_ + "/" + std::to_string(i), file_);
  }

  void expect_fields(std::initializer_list<const char*> keys) const {
    if (!value_.is_object()) fail("expected an object");
    std::set<std::string> known(keys.begin(), keys.end());
    for (auto it = value_.begin(); it != value_.end(); ++it)
      if (!known.count(it.key())) fail("unknown field '" + it.key() + "'");
  }
  std::size_t array_size() const {
    if (!value_.is_array()) fail("expected an array");
    return value_.size();
  }
  std::size_t array_size(std::size_t expected) const {
    const std::size_t n = array_size();
    if (n != expected)
      fail("expected " + std::to_string(expected) + " elements, found " + std::to_string(n));
    return n;
  }
  std::string string() const {
    if (!value_.is_string()) fail("expected a string");
    return value_.get<std::string>();
  }
  std::int64_t integer(std::int64_t min, std::int64_t max) const {
    if (!value_.is_number_integer()) fail("expected an integer");
    const std::int64_t v =
        value_.is_number_unsigned()
            ? static_cast<std::int64_t>(std::min<std::uint64_t>(
                  value_.get<std::uint64_t>(), static_cast<std::uint64_t>(max) + 1))
            : value_.get<std::int64_t>();
    if (v < min || v > max)
      fail("value " + std::to_string(v) + " outside [" + std::to_string(min) + ", " +
           std::to_string(max) + "]");
    return v;
  }
  // Always finite: the JSON parser rejects NaN, Infinity and overflowing literals.
  double number() const {
    if (!value_.is_number()) fail("expected a number");
    return value_.get<double>();
  }
  std::vector<double> numbers() const {
    std::vector<double> out(array_size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = element(i).number();
    return out;
  }
  template <class IdType>
  IdType id() const {
    if (value_.is_null()) return IdType();
    return IdType(static_cast<std::int32_t>(integer(0, std::numeric_limits<std::int32_t>::max())));
  }
  const std::string& pointer() const { return pointer_; }

 private:
  const Json& value_;
  std::string pointer_;
  const std::string& file_;
};

Patch patch_from_json(const Node& node) {
  node.expect_fields({"degree_u", "degree_v", "knots_u", "knots_v", "count_u", "count_v",
                      "control_points", "face", "corners", "edges"});
  const int degree_u = static_cast<int>(node.field("degree_u").integer(0, kMaxDegree));
  const int degree_v = static_cast<int>(node.field("degree_v").integer(0, kMaxDegree));
  const std::int64_t max_count = std::numeric_limits<std::int32_t>::max();
  const std::int64_t count_u = node.field("count_u").integer(1, max_count);
  const std::int64_t count_v = node.field("count_v").integer(1, max_count);
  const Node knots_u = node.field("knots_u");
  const Node knots_v = node.field("knots_v");
  knots_u.array_size(static_cast<std::size_t>(count_u + degree_u + 1));
  knots_v.array_size(static_cast<std::size_t>(count_v + degree_v + 1));

  const Node coordinates = node.field("control_points");
  const std::size_t point_count = coordinates.array_size();
  if (point_count % 3 != 0 || static_cast<double>(point_count / 3) !=
                                  static_cast<double>(count_u) * static_cast<double>(count_v))
    coordinates.fail("expected 3 * count_u * count_v = " + std::to_string(3 * count_u * count_v) +
                     " numbers, found " + std::to_string(point_count));
  std::vector<Eigen::Vector3d> points(point_count / 3);
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int c = 0; c < 3; ++c) points[k][c] = coordinates.element(3 * k + c).number();

  std::vector<double> knot_values_u = knots_u.numbers();
  std::vector<double> knot_values_v = knots_v.numbers();
  Patch patch;
  try {
    patch.surface =
        BSplineSurface(degree_u, degree_v, std::move(knot_values_u), std::move(knot_values_v),
                       static_cast<int>(count_u), static_cast<int>(count_v), std::move(points));
  } catch (const InputError& e) {
    node.fail(e.what());
  }
  patch.face = node.field("face").id<FaceId>();
  const Node corners = node.field("corners");
  const Node edges = node.field("edges");
  corners.array_size(4);
  edges.array_size(4);
  for (std::size_t k = 0; k < 4; ++k) {
    patch.corners[k] = corners.element(k).id<VertexId>();
    patch.edges[k] = edges.element(k).id<EdgeId>();
  }
  return patch;
}

PatchBoundary boundary_from_json(const Node& node, std::size_t patch_count) {
  node.expect_fields({"patch", "side"});
  PatchBoundary b;
  if (patch_count == 0) node.fail("adjacency given but there are no patches");
  b.patch = PatchId(static_cast<std::int32_t>(
      node.field("patch").integer(0, static_cast<std::int64_t>(patch_count) - 1)));
  const Node side = node.field("side");
  const std::string name = side.string();
  for (std::size_t k = 0; k < kSideNames.size(); ++k)
    if (name == kSideNames[k]) {
      b.side = static_cast<PatchSide>(k);
      return b;
    }
  side.fail("unknown side '" + name + "' (expected south, east, north or west)");
}

}  // namespace

// Streamed one patch at a time, so that only one patch's JSON is in memory; the bytes are those
// of dumping the whole document at once (keys in this order, no spaces).
void write_native(std::ostream& out, const PatchSet& patch_set, const std::string& source) {
  std::string header = Json{
      {"format", kNativeFormatName},
      {"version", kNativeFormatVersion},
      {"method", patch_set.method},
      {"source", source}}.dump();
  header.pop_back();
  out << header << R"(,"patches":[)";
  for (std::size_t i = 0; i < patch_set.patches.size(); ++i)
    out << (i == 0 ? "" : ",") << patch_to_json(patch_set.patches[i], i).dump();
  out << R"(],"adjacency":[)";
  for (std::size_t i = 0; i < patch_set.adjacency.size(); ++i) {
    const PatchAdjacency& a = patch_set.adjacency[i];
    out << (i == 0 ? "" : ",")
        << Json{{"a", boundary_to_json(a.a)}, {"b", boundary_to_json(a.b)}}.dump();
  }
  out << "]}\n";
}

NativeDocument read_native(std::istream& in, const std::string& file_name) {
  Json json;
  try {
    json = Json::parse(in);
  } catch (const Json::exception& e) {  // syntax errors and numbers beyond the double range
    throw InputError(file_name + ": not valid JSON: " + e.what());
  }
  const Node root(json, "", file_name);
  root.expect_fields({"format", "version", "method", "source", "patches", "adjacency"});
  const Node format = root.field("format");
  if (format.string() != kNativeFormatName)
    format.fail("expected \"" + std::string(kNativeFormatName) +
                "\", this is not a meshspline "
                "result file");
  const Node version = root.field("version");
  if (version.integer(std::numeric_limits<std::int64_t>::min(),
                      std::numeric_limits<std::int64_t>::max()) != kNativeFormatVersion)
    version.fail("unsupported version (this build reads version " +
                 std::to_string(kNativeFormatVersion) + ")");

  NativeDocument document;
  document.patch_set.method = root.field("method").string();
  document.source = root.field("source").string();
  const Node patches = root.field("patches");
  document.patch_set.patches.reserve(patches.array_size());
  for (std::size_t i = 0; i < patches.array_size(); ++i)
    document.patch_set.patches.push_back(patch_from_json(patches.element(i)));
  const Node adjacency = root.field("adjacency");
  for (std::size_t i = 0; i < adjacency.array_size(); ++i) {
    const Node entry = adjacency.element(i);
    entry.expect_fields({"a", "b"});
    const std::size_t n = document.patch_set.patches.size();
    const PatchAdjacency a{boundary_from_json(entry.field("a"), n),
                           boundary_from_json(entry.field("b"), n)};
    if (a.a.patch == a.b.patch && a.a.side == a.b.side)
      entry.fail("a patch side cannot be adjacent to itself");
    document.patch_set.adjacency.push_back(a);
  }
  return document;
}

}  // namespace meshspline::io
