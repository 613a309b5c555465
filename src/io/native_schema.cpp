#include "io/native_schema.hpp"

#include <array>
#include <limits>
#include <set>

#include "meshspline/error.hpp"

namespace meshspline::io {

namespace {

constexpr std::array<const char*, 4> kSideNames = {"south", "east", "north", "west"};

// Highest degree accepted on reading (the spline layer's own limit is lower); keeps
// count + degree + 1 far from int overflow.
constexpr std::int64_t kMaxDegree = 64;

template <class Tag>
NativeJson id_to_json(Id<Tag> id) {
  return id.valid() ? NativeJson(id.value) : NativeJson(nullptr);
}

template <class IdType>
IdType id_from_json(const JsonNode& node) {
  if (node.is_null()) return IdType();
  return IdType(
      static_cast<std::int32_t>(node.integer(0, std::numeric_limits<std::int32_t>::max())));
}

NativeJson boundary_to_json(const PatchBoundary& b) {
  return NativeJson{{"patch", b.patch.value},
                    {"side", kSideNames[static_cast<std::size_t>(b.side)]}};
}

PatchBoundary boundary_from_json(const JsonNode& node, std::size_t patch_count) {
  node.expect_fields({"patch", "side"});
  PatchBoundary b;
  if (patch_count == 0) node.fail("adjacency given but there are no patches");
  b.patch = PatchId(static_cast<std::int32_t>(
      node.field("patch").integer(0, static_cast<std::int64_t>(patch_count) - 1)));
  const JsonNode side = node.field("side");
  const std::string name = side.string();
  for (std::size_t k = 0; k < kSideNames.size(); ++k)
    if (name == kSideNames[k]) {
      b.side = static_cast<PatchSide>(k);
      return b;
    }
  side.fail("unknown side '" + name + "' (expected south, east, north or west)");
}

// A file path may be any bytes; the document's strings are UTF-8, so the bytes that are not
// become U+FFFD (nlohmann's replacing dump, read back).
std::string as_utf8(const std::string& text) {
  return NativeJson::parse(
             NativeJson(text).dump(-1, ' ', false, NativeJson::error_handler_t::replace))
      .get<std::string>();
}

}  // namespace

NativeJson native_header(const std::string& method, const std::string& source) {
  return NativeJson{{"format", kNativeFormatName},
                    {"version", kNativeFormatVersion},
                    {"method", method},
                    {"source", as_utf8(source)}};
}

NativeJson patch_to_json(const Patch& patch, std::size_t index) {
  const BSplineSurface& s = patch.surface;
  if (s.control_points().empty())
    throw InputError("cannot write the native format: patch " + std::to_string(index) +
                     " has no surface");
  std::vector<double> points;
  points.reserve(3 * s.control_points().size());
  for (const Eigen::Vector3d& p : s.control_points())
    points.insert(points.end(), {p.x(), p.y(), p.z()});
  NativeJson corners = NativeJson::array();
  for (VertexId v : patch.corners) corners.push_back(id_to_json(v));
  NativeJson edges = NativeJson::array();
  for (EdgeId e : patch.edges) edges.push_back(id_to_json(e));
  NativeJson json{{"degree_u", s.degree_u()}, {"degree_v", s.degree_v()},
                  {"knots_u", s.knots_u()},   {"knots_v", s.knots_v()},
                  {"count_u", s.count_u()},   {"count_v", s.count_v()},
                  {"control_points", points}, {"face", id_to_json(patch.face)},
                  {"corners", corners},       {"edges", edges}};
  if (patch.face_corners[0].valid()) {
    NativeJson face_corners = NativeJson::array();
    for (VertexId v : patch.face_corners) face_corners.push_back(id_to_json(v));
    json["face_corners"] = face_corners;
  }
  return json;
}

NativeJson adjacency_to_json(const PatchAdjacency& adjacency) {
  return NativeJson{{"a", boundary_to_json(adjacency.a)}, {"b", boundary_to_json(adjacency.b)}};
}

void JsonNode::fail(const std::string& problem) const {
  throw InputError(file_ + ": " + (pointer_.empty() ? "/" : pointer_) + ": " + problem);
}

JsonNode JsonNode::field(const std::string& key) const {
  if (!value_.is_object()) fail("expected an object");
  auto it = value_.find(key);
  if (it == value_.end()) fail("missing field '" + key + "'");
  return JsonNode(*it, pointer_ + "/" + key, file_);
}

JsonNode JsonNode::element(std::size_t i) const {
  return JsonNode(value_[i], pointer_ + "/" + std::to_string(i), file_);
}

void JsonNode::expect_fields(std::initializer_list<const char*> keys) const {
  if (!value_.is_object()) fail("expected an object");
  std::set<std::string> known(keys.begin(), keys.end());
  for (auto it = value_.begin(); it != value_.end(); ++it)
    if (!known.count(it.key())) fail("unknown field '" + it.key() + "'");
}

std::size_t JsonNode::array_size() const {
  if (!value_.is_array()) fail("expected an array");
  return value_.size();
}

std::size_t JsonNode::array_size(std::size_t expected) const {
  const std::size_t n = array_size();
  if (n != expected)
    fail("expected " + std::to_string(expected) + " elements, found " + std::to_string(n));
  return n;
}

// JSON text is UTF-8 (RFC 8259) and nlohmann's parser checks it; BJData strings are any bytes,
// which the .msp writer would refuse later, so they are checked here (dump does it).
std::string JsonNode::string() const {
  if (!value_.is_string()) fail("expected a string");
  try {
    static_cast<void>(value_.dump());
  } catch (const NativeJson::type_error&) {
    fail("not valid UTF-8");
  }
  return value_.get<std::string>();
}

std::int64_t JsonNode::integer(std::int64_t min, std::int64_t max) const {
  if (!value_.is_number_integer()) fail("expected an integer");
  const auto outside = [&](const std::string& value) {
    fail("value " + value + " outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  };
  // Unsigned values above the int64 range are named as they are, not wrapped.
  if (value_.is_number_unsigned() &&
      (max < 0 || value_.get<std::uint64_t>() > static_cast<std::uint64_t>(max)))
    outside(std::to_string(value_.get<std::uint64_t>()));
  const std::int64_t v = value_.get<std::int64_t>();
  if (v < min || v > max) outside(std::to_string(v));
  return v;
}

// Finite in JSON text (the parser rejects NaN, Infinity and overflowing literals); BJData can
// hold non-finite doubles, which the B-spline constructor rejects.
double JsonNode::number() const {
  if (!value_.is_number()) fail("expected a number");
  return value_.get<double>();
}

// The element's pointer is only built for a message: reading a G2 patch's 2700 coordinates
// would otherwise build as many strings.
std::vector<double> JsonNode::numbers() const {
  std::vector<double> out(array_size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!value_[i].is_number()) element(i).fail("expected a number");
    out[i] = value_[i].get<double>();
  }
  return out;
}

void check_format_and_version(const JsonNode& root) {
  const JsonNode format = root.field("format");
  if (format.string() != kNativeFormatName)
    format.fail("expected \"" + std::string(kNativeFormatName) +
                "\", this is not a meshspline result file");
  const JsonNode version = root.field("version");
  if (version.integer(std::numeric_limits<std::int64_t>::min(),
                      std::numeric_limits<std::int64_t>::max()) != kNativeFormatVersion)
    version.fail("unsupported version (this build reads version " +
                 std::to_string(kNativeFormatVersion) + ")");
}

Patch patch_from_json(const JsonNode& node) {
  node.expect_fields({"degree_u", "degree_v", "knots_u", "knots_v", "count_u", "count_v",
                      "control_points", "face", "corners", "edges", "face_corners"});
  const int degree_u = static_cast<int>(node.field("degree_u").integer(0, kMaxDegree));
  const int degree_v = static_cast<int>(node.field("degree_v").integer(0, kMaxDegree));
  const std::int64_t max_count = std::numeric_limits<std::int32_t>::max();
  const std::int64_t count_u = node.field("count_u").integer(1, max_count);
  const std::int64_t count_v = node.field("count_v").integer(1, max_count);
  const JsonNode knots_u = node.field("knots_u");
  const JsonNode knots_v = node.field("knots_v");
  knots_u.array_size(static_cast<std::size_t>(count_u + degree_u + 1));
  knots_v.array_size(static_cast<std::size_t>(count_v + degree_v + 1));

  const JsonNode coordinates = node.field("control_points");
  const std::size_t point_count = coordinates.array_size();
  // Below 3 * 2^62, no overflow for counts up to 2^31 - 1.
  const std::uint64_t expected_count =
      3 * static_cast<std::uint64_t>(count_u) * static_cast<std::uint64_t>(count_v);
  if (point_count != expected_count)
    coordinates.fail("expected 3 * count_u * count_v = " + std::to_string(expected_count) +
                     " numbers, found " + std::to_string(point_count));
  const std::vector<double> xyz = coordinates.numbers();
  std::vector<Eigen::Vector3d> points(point_count / 3);
  for (std::size_t k = 0; k < points.size(); ++k)
    points[k] = Eigen::Vector3d(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);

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
  patch.face = id_from_json<FaceId>(node.field("face"));
  const JsonNode corners = node.field("corners");
  const JsonNode edges = node.field("edges");
  corners.array_size(4);
  edges.array_size(4);
  for (std::size_t k = 0; k < 4; ++k) {
    patch.corners[k] = id_from_json<VertexId>(corners.element(k));
    patch.edges[k] = id_from_json<EdgeId>(edges.element(k));
  }
  if (node.has_field("face_corners")) {
    const JsonNode face_corners = node.field("face_corners");
    face_corners.array_size(4);
    for (std::size_t k = 0; k < 4; ++k)
      patch.face_corners[k] = id_from_json<VertexId>(face_corners.element(k));
  }
  return patch;
}

PatchAdjacency adjacency_from_json(const JsonNode& node, std::size_t patch_count) {
  node.expect_fields({"a", "b"});
  const PatchAdjacency a{boundary_from_json(node.field("a"), patch_count),
                         boundary_from_json(node.field("b"), patch_count)};
  if (a.a.patch == a.b.patch && a.a.side == a.b.side)
    node.fail("a patch side cannot be adjacent to itself");
  return a;
}

}  // namespace meshspline::io
