#include "io/native_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

#include "io/patch_fixtures.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

using testing::pillowed_cube;
using testing::sphere_like_patch;

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

void expect_bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_TRUE(same_bits(a[k], b[k])) << "value " << k << ": " << a[k] << " vs " << b[k];
}

void expect_bitwise_equal(const PatchSet& a, const PatchSet& b) {
  EXPECT_EQ(a.method, b.method);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (std::size_t i = 0; i < a.patches.size(); ++i) {
    const BSplineSurface& sa = a.patches[i].surface;
    const BSplineSurface& sb = b.patches[i].surface;
    EXPECT_EQ(sa.degree_u(), sb.degree_u());
    EXPECT_EQ(sa.degree_v(), sb.degree_v());
    EXPECT_EQ(sa.count_u(), sb.count_u());
    EXPECT_EQ(sa.count_v(), sb.count_v());
    expect_bitwise_equal(sa.knots_u(), sb.knots_u());
    expect_bitwise_equal(sa.knots_v(), sb.knots_v());
    ASSERT_EQ(sa.control_points().size(), sb.control_points().size());
    for (std::size_t k = 0; k < sa.control_points().size(); ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_TRUE(same_bits(sa.control_points()[k][c], sb.control_points()[k][c]))
            << "patch " << i << " point " << k;
    EXPECT_EQ(a.patches[i].face, b.patches[i].face);
    EXPECT_EQ(a.patches[i].corners, b.patches[i].corners);
    EXPECT_EQ(a.patches[i].face_corners, b.patches[i].face_corners);
    EXPECT_EQ(a.patches[i].edges, b.patches[i].edges);
  }
  ASSERT_EQ(a.adjacency.size(), b.adjacency.size());
  for (std::size_t k = 0; k < a.adjacency.size(); ++k) {
    EXPECT_EQ(a.adjacency[k].a.patch, b.adjacency[k].a.patch);
    EXPECT_EQ(a.adjacency[k].a.side, b.adjacency[k].a.side);
    EXPECT_EQ(a.adjacency[k].b.patch, b.adjacency[k].b.patch);
    EXPECT_EQ(a.adjacency[k].b.side, b.adjacency[k].b.side);
  }
}

// Both encodings, JSON text (.msp) and binary (.mspb).
std::vector<NativeDocument> round_trips(const PatchSet& set, const std::string& source) {
  std::stringstream text, binary;
  write_native(text, set, source);
  write_native_binary(binary, set, source);
  return {read_native(text, "round-trip.msp"), read_native_binary(binary, "round-trip.mspb")};
}

// Control points that stress decimal conversion: subnormals, signed zeros, the extremes of
// the double range, values with no short decimal form, and random bit patterns.
std::vector<Eigen::Vector3d> awkward_points(std::size_t count) {
  std::vector<double> values = {-0.0,
                                0.0,
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                2.2250738585072009e-308,  // largest subnormal
                                std::numeric_limits<double>::min(),
                                1e308,
                                -std::numeric_limits<double>::max(),
                                0.1,
                                1.0 / 3.0,
                                std::nextafter(1.0, 2.0),
                                9007199254740993.0};
  std::mt19937_64 random(42);
  while (values.size() < 3 * count) {
    const double v = std::bit_cast<double>(random());
    if (std::isfinite(v)) values.push_back(v);
  }
  std::vector<Eigen::Vector3d> points(count);
  for (std::size_t k = 0; k < count; ++k)
    points[k] = Eigen::Vector3d(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
  return points;
}

TEST(NativeFormat, RoundTripIsBitExactForCubeAndSphere) {
  for (const PatchSet& set : {pillowed_cube(3, 0.4), pillowed_cube(5, 0.25), sphere_like_patch()}) {
    for (const NativeDocument& back : round_trips(set, "meshes/input file.obj")) {
      EXPECT_EQ(back.source, "meshes/input file.obj");
      expect_bitwise_equal(set, back.patch_set);
    }
  }
}

// A patch on a flipped triangle has no input face but its triangle's corners.
TEST(NativeFormat, FaceCornersOfAFlippedTriangleRoundTrip) {
  PatchSet set = pillowed_cube(3, 0.4);
  set.patches[1].face = FaceId();
  set.patches[1].face_corners = {VertexId(4), VertexId(7), VertexId(2), VertexId()};
  for (const NativeDocument& back : round_trips(set, "flipped.obj")) {
    expect_bitwise_equal(set, back.patch_set);
    EXPECT_FALSE(back.patch_set.patches[0].face_corners[0].valid());
  }
}

// A path in Latin-1 (any bytes are a POSIX file name): both encodings store and read back
// the same UTF-8 text, the byte that is not UTF-8 replaced by U+FFFD.
TEST(NativeFormat, SourceThatIsNotUtf8IsStoredWithAReplacementCharacter) {
  for (const NativeDocument& back : round_trips(sphere_like_patch(), "caf\xe9.obj"))
    EXPECT_EQ(back.source, "caf\xef\xbf\xbd.obj");
}

TEST(NativeFormat, RoundTripIsBitExactForAwkwardDoubles) {
  PatchSet set;
  set.method = "g2 \"quoted\" \xc3\xa9";
  const int count_u = 12, count_v = 10;
  // Knots with a subnormal, -0.0 next to 0.0, and extreme magnitudes.
  const std::vector<double> knots_u = {-1e308, -1e308, -1e308, -1e-300, -0.0,          0.0,
                                       5e-324, 1e-310, 0.1,    0.7,     1.0 / 3.0 + 1, 2,
                                       1e300,  1e308,  1e308,  1e308};
  std::vector<double> knots_v = {-0.0, -0.0, -0.0, -0.0};
  for (int k = 1; k <= count_v - 4; ++k) knots_v.push_back(std::ldexp(1.0, -1070 + 200 * k));
  knots_v.insert(knots_v.end(), 4, std::numeric_limits<double>::max());
  Patch patch;
  patch.surface = BSplineSurface(3, 3, knots_u, knots_v, count_u, count_v,
                                 awkward_points(static_cast<std::size_t>(count_u * count_v)));
  set.patches = {patch, patch};
  set.adjacency = {{{PatchId(0), PatchSide::kEast}, {PatchId(1), PatchSide::kWest}}};
  for (const NativeDocument& back : round_trips(set, "")) expect_bitwise_equal(set, back.patch_set);
}

TEST(NativeFormat, EmptyPatchSetRoundTrips) {
  PatchSet set;
  set.method = "none";
  for (const NativeDocument& back : round_trips(set, "x.obj")) {
    EXPECT_TRUE(back.patch_set.patches.empty());
    EXPECT_TRUE(back.patch_set.adjacency.empty());
    EXPECT_EQ(back.patch_set.method, "none");
    EXPECT_EQ(back.source, "x.obj");
  }
}

TEST(NativeFormat, SameInputGivesSameBytes) {
  std::stringstream first, second;
  write_native(first, pillowed_cube(3, 0.4), "cube.obj");
  write_native(second, pillowed_cube(3, 0.4), "cube.obj");
  EXPECT_EQ(first.str(), second.str());
  std::stringstream first_binary, second_binary;
  write_native_binary(first_binary, pillowed_cube(3, 0.4), "cube.obj");
  write_native_binary(second_binary, pillowed_cube(3, 0.4), "cube.obj");
  EXPECT_EQ(first_binary.str(), second_binary.str());
}

std::string document_with(const std::string& replace, const std::string& by) {
  std::stringstream stream;
  write_native(stream, sphere_like_patch(), "in.obj");
  std::string text = stream.str();
  const std::size_t at = text.find(replace);
  EXPECT_NE(at, std::string::npos) << replace;
  if (at != std::string::npos) text.replace(at, replace.size(), by);
  return text;
}

std::string read_error(const std::string& text) {
  std::stringstream stream(text);
  try {
    read_native(stream, "bad.msp");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(NativeFormat, ReadingNamesTheJsonPathOfABadValue) {
  EXPECT_EQ(read_error(document_with("\"degree_u\":3", "\"degree_u\":-3")),
            "bad.msp: /patches/0/degree_u: value -3 outside [0, 64]");
  EXPECT_EQ(read_error(document_with("\"degree_u\":3", "\"degree_u\":3.5")),
            "bad.msp: /patches/0/degree_u: expected an integer");
  EXPECT_EQ(read_error(document_with("\"knots_u\":[2.0", "\"knots_u\":[\"2\"")),
            "bad.msp: /patches/0/knots_u/0: expected a number");
  EXPECT_NE(read_error(document_with("\"control_points\":[", "\"control_points\":[1e999,"))
                .find("bad.msp: not valid JSON: [json.exception.out_of_range.406] number overflow"),
            std::string::npos);
  EXPECT_NE(read_error(document_with("\"control_points\":[", "\"control_points\":[NaN,"))
                .find("bad.msp: not valid JSON"),
            std::string::npos);
  EXPECT_EQ(read_error(document_with("\"control_points\":[", "\"control_points\":[1,")),
            "bad.msp: /patches/0/control_points: expected 3 * count_u * count_v = 90 numbers, "
            "found 91");
  EXPECT_EQ(read_error(document_with("\"count_v\":5", "\"count_v\":4")),
            "bad.msp: /patches/0/knots_v: expected 7 elements, found 8");
  EXPECT_EQ(read_error(document_with("\"version\":1", "\"version\":2")),
            "bad.msp: /version: unsupported version (this build reads version 1)");
  EXPECT_EQ(read_error(document_with("\"format\":\"meshspline-patchset\"", "\"format\":\"x\"")),
            "bad.msp: /format: expected \"meshspline-patchset\", this is not a meshspline "
            "result file");
  EXPECT_EQ(read_error(document_with("\"face\":0", "\"face\":0,\"colour\":1")),
            "bad.msp: /patches/0: unknown field 'colour'");
  EXPECT_EQ(read_error(document_with("\"corners\":[0,1,null,7]", "\"corners\":[0,1,7]")),
            "bad.msp: /patches/0/corners: expected 4 elements, found 3");
  EXPECT_EQ(read_error(document_with("\"edges\":[3,null,2,9]", "\"edges\":[3,null,2,-9]")),
            "bad.msp: /patches/0/edges/3: value -9 outside [0, 2147483647]");
  // An unsigned value beyond the int64 range is named as written.
  EXPECT_EQ(read_error(document_with("\"edges\":[3,null,2,9]",
                                     "\"edges\":[3,null,2,18446744073709551615]")),
            "bad.msp: /patches/0/edges/3: value 18446744073709551615 outside [0, 2147483647]");
  EXPECT_EQ(read_error(document_with("\"source\":\"in.obj\",", "")),
            "bad.msp: /: missing field 'source'");
  EXPECT_EQ(read_error(document_with("\"adjacency\":[]",
                                     "\"adjacency\":[{\"a\":{\"patch\":0,\"side\":\"east\"},"
                                     "\"b\":{\"patch\":1,\"side\":\"west\"}}]")),
            "bad.msp: /adjacency/0/b/patch: value 1 outside [0, 0]");
  EXPECT_EQ(read_error(document_with("\"adjacency\":[]",
                                     "\"adjacency\":[{\"a\":{\"patch\":0,\"side\":\"east\"},"
                                     "\"b\":{\"patch\":0,\"side\":\"up\"}}]")),
            "bad.msp: /adjacency/0/b/side: unknown side 'up' (expected south, east, north or "
            "west)");
  EXPECT_NE(read_error("[1, 2").find("bad.msp: not valid JSON"), std::string::npos);
  EXPECT_EQ(read_error("[1, 2]"), "bad.msp: /: expected an object");
}

TEST(NativeFormat, InvalidKnotsAreReportedWithThePatchPath) {
  // Decreasing knots: the B-spline constructor's message, prefixed by the patch's path.
  const std::string error = read_error(
      document_with("\"knots_u\":[2.0,2.0,2.0,2.0,3.5", "\"knots_u\":[2.0,2.0,2.0,2.0,1.5"));
  EXPECT_EQ(error.rfind("bad.msp: /patches/0: ", 0), 0u) << error;
  EXPECT_NE(error.find("u direction"), std::string::npos) << error;
}

}  // namespace
}  // namespace meshspline::io
