// The .mspb encoding: its frames walked with an independent reader (a bitwise CRC-32 and
// nlohmann's BJData decoder), compared document by document with the .msp text, and read back
// after truncation, flipped bytes and crafted documents.
#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/native_format.hpp"
#include "io/patch_fixtures.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

using Json = nlohmann::ordered_json;
using testing::pillowed_cube;
using testing::sphere_like_patch;

constexpr std::size_t kSignatureSize = 8;

// CRC-32 (ISO-HDLC, as in zlib and PNG) bit by bit, reflected polynomial 0xEDB88320.
std::uint32_t reference_crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::uint64_t little_endian(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t value = 0;
  for (int k = 0; k < count; ++k)
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
  return value;
}

std::string little_endian_bytes(std::uint64_t value, int count) {
  std::string bytes;
  for (int k = 0; k < count; ++k) bytes.push_back(static_cast<char>((value >> (8 * k)) & 0xff));
  return bytes;
}

struct Frame {
  std::size_t offset;  // of its byte count
  std::string document;
  std::uint32_t stored_crc;
};

std::vector<Frame> frames_of(const std::string& file) {
  std::vector<Frame> frames;
  std::size_t at = kSignatureSize;
  while (at < file.size()) {
    const std::size_t size = little_endian(file, at, 8);
    frames.push_back({at, file.substr(at + 8, size),
                      static_cast<std::uint32_t>(little_endian(file, at + 8 + size, 4))});
    at += 8 + size + 4;
  }
  EXPECT_EQ(at, file.size());
  return frames;
}

std::string frame_bytes(const Json& document) {
  std::vector<std::uint8_t> bytes;
  Json::to_bjdata(document, bytes, true, true);
  const std::string text(bytes.begin(), bytes.end());
  return little_endian_bytes(text.size(), 8) + text + little_endian_bytes(reference_crc32(text), 4);
}

std::string binary_of(const PatchSet& set, const std::string& source) {
  std::stringstream stream;
  write_native_binary(stream, set, source);
  return stream.str();
}

std::string read_error(const std::string& bytes) {
  std::stringstream stream(bytes);
  try {
    read_native_binary(stream, "bad.mspb");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(NativeBinary, FramesHoldTheMspDocumentsWithTheirCrc32) {
  const PatchSet cube = pillowed_cube(5, 0.25);
  const std::string file = binary_of(cube, "cube.obj");
  EXPECT_EQ(file.substr(0, kSignatureSize), std::string("\x89MSPB\r\n\x1a", kSignatureSize));
  std::stringstream text;
  write_native(text, cube, "cube.obj");
  const Json msp = Json::parse(text.str());

  const std::vector<Frame> frames = frames_of(file);
  ASSERT_EQ(frames.size(), 1 + cube.patches.size() + 1);
  for (const Frame& frame : frames) EXPECT_EQ(frame.stored_crc, reference_crc32(frame.document));
  std::vector<Json> documents;
  for (const Frame& frame : frames) documents.push_back(Json::from_bjdata(frame.document));

  EXPECT_EQ(documents.front(), (Json{{"format", "meshspline-patchset"},
                                     {"version", 1},
                                     {"method", "test-cube"},
                                     {"source", "cube.obj"},
                                     {"patch_count", 6}}));
  for (std::size_t i = 0; i < cube.patches.size(); ++i)
    EXPECT_EQ(documents[1 + i], msp["patches"][i]) << "patch " << i;
  EXPECT_EQ(documents.back(), (Json{{"adjacency", msp["adjacency"]}}));

  // Control points as one typed float64 array: 8 bytes per coordinate plus its annotation.
  const std::size_t coordinates = 3 * 6 * 6;
  const std::string typed = "[$D#";
  EXPECT_NE(frames[1].document.find(typed), std::string::npos);
  EXPECT_LT(frames[1].document.size(), 8 * coordinates + 2 * 8 * 12 + 200);
  EXPECT_GT(frames[1].document.size(), 8 * coordinates);
}

TEST(NativeBinary, TruncationNamesTheDocumentAndWhereTheFileEnds) {
  const PatchSet cube = pillowed_cube(3, 0.4);
  const std::string file = binary_of(cube, "cube.obj");
  const std::vector<Frame> frames = frames_of(file);
  const auto name = [&](std::size_t frame) {
    if (frame == 0) return std::string("the header");
    if (frame == frames.size() - 1) return std::string("the adjacency");
    return "patch " + std::to_string(frame - 1) + " of 6";
  };
  EXPECT_EQ(read_error(""),
            "bad.mspb: not a .mspb file (it does not start with the .mspb signature)");
  EXPECT_EQ(read_error(file.substr(0, 5)), read_error(""));
  for (std::size_t frame = 0; frame < frames.size(); ++frame) {
    const std::size_t start = frames[frame].offset;
    const std::size_t end = start + 8 + frames[frame].document.size() + 4;
    // At the frame start, inside its byte count, inside the document, inside the checksum.
    for (std::size_t cut :
         {start, start + 3, start + 8 + frames[frame].document.size() / 2, end - 1}) {
      EXPECT_EQ(read_error(file.substr(0, cut)),
                "bad.mspb: " + name(frame) + " at byte " + std::to_string(start) +
                    ": the file is truncated (it ends at byte " + std::to_string(cut) + ")")
          << "cut at " << cut;
    }
  }
  EXPECT_EQ(read_error(file + "x"), "bad.mspb: unexpected bytes after the adjacency, at byte " +
                                        std::to_string(file.size()));
}

TEST(NativeBinary, AFlippedByteIsReportedWithItsDocument) {
  const std::string file = binary_of(pillowed_cube(3, 0.4), "cube.obj");
  const std::vector<Frame> frames = frames_of(file);
  const auto flipped = [&](std::size_t at) {
    std::string bytes = file;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x10);
    return bytes;
  };
  // A byte of a control point of patch 2 (the last coordinate of its typed array).
  const std::size_t patch2 = frames[3].offset;
  const std::size_t points_end = patch2 + 8 + frames[3].document.find("face") - 2;
  EXPECT_EQ(read_error(flipped(points_end - 1)), "bad.mspb: patch 2 of 6 at byte " +
                                                     std::to_string(patch2) +
                                                     ": checksum mismatch, the file is corrupt");
  // The checksum itself, and a byte of the header's method name.
  EXPECT_EQ(read_error(flipped(patch2 + 8 + frames[3].document.size())),
            "bad.mspb: patch 2 of 6 at byte " + std::to_string(patch2) +
                ": checksum mismatch, the file is corrupt");
  EXPECT_EQ(read_error(flipped(8 + 8 + frames[0].document.find("test-cube"))),
            "bad.mspb: the header at byte 8: checksum mismatch, the file is corrupt");
  // The highest byte of a byte count: far beyond the end, found without allocating it.
  std::string huge = file;
  huge[frames[4].offset + 7] = static_cast<char>(0x7f);
  EXPECT_EQ(read_error(huge).rfind("bad.mspb: patch 3 of 6 at byte " +
                                       std::to_string(frames[4].offset) + ": the file is truncated",
                                   0),
            0u)
      << read_error(huge);
  EXPECT_EQ(read_error(flipped(1)), read_error(""));
}

// Well-framed documents with bad content get the .msp reader's messages, after the frame's
// position.
TEST(NativeBinary, BadDocumentsAreNamedByPositionAndJsonPointer) {
  const std::string signature("\x89MSPB\r\n\x1a", kSignatureSize);
  const Json header = {{"format", "meshspline-patchset"},
                       {"version", 1},
                       {"method", "m"},
                       {"source", ""},
                       {"patch_count", 1}};
  const std::string sphere = binary_of(sphere_like_patch(), "");
  const std::vector<Frame> frames = frames_of(sphere);
  Json patch = Json::from_bjdata(frames[1].document);
  const std::string patch_frame = frame_bytes(patch);
  const std::string no_adjacency = frame_bytes(Json{{"adjacency", Json::array()}});

  Json version2 = header;
  version2["version"] = 2;
  EXPECT_EQ(read_error(signature + frame_bytes(version2) + patch_frame + no_adjacency),
            "bad.mspb: the header at byte 8: /version: unsupported version (this build reads "
            "version 1)");
  Json latin1 = header;
  latin1["method"] = "caf\xe9";
  EXPECT_EQ(read_error(signature + frame_bytes(latin1) + patch_frame + no_adjacency),
            "bad.mspb: the header at byte 8: /method: not valid UTF-8");
  Json extra = header;
  extra["patches"] = Json::array();
  EXPECT_EQ(read_error(signature + frame_bytes(extra)),
            "bad.mspb: the header at byte 8: /: unknown field 'patches'");

  const std::string start = signature + frame_bytes(header);
  const std::string at_patch = "bad.mspb: patch 0 of 1 at byte " + std::to_string(start.size());
  Json nan_point = patch;
  nan_point["control_points"][4] = std::numeric_limits<double>::quiet_NaN();
  const std::string nan_error = read_error(start + frame_bytes(nan_point) + no_adjacency);
  EXPECT_EQ(nan_error.rfind(at_patch + ": /patches/0: ", 0), 0u) << nan_error;
  EXPECT_NE(nan_error.find("not finite"), std::string::npos) << nan_error;
  Json short_knots = patch;
  short_knots["knots_v"].erase(0);
  EXPECT_EQ(read_error(start + frame_bytes(short_knots) + no_adjacency),
            at_patch + ": /patches/0/knots_v: expected 8 elements, found 7");

  const std::string at_adjacency =
      "bad.mspb: the adjacency at byte " + std::to_string(start.size() + patch_frame.size());
  const Json to_patch1 = {
      {"adjacency",
       {{{"a", {{"patch", 0}, {"side", "east"}}}, {"b", {{"patch", 1}, {"side", "west"}}}}}}};
  EXPECT_EQ(read_error(start + patch_frame + frame_bytes(to_patch1)),
            at_adjacency + ": /adjacency/0/b/patch: value 1 outside [0, 0]");
  EXPECT_EQ(read_error(start + patch_frame + frame_bytes(Json::array())),
            at_adjacency + ": /: expected an object");
  EXPECT_EQ(read_error(start + patch_frame + no_adjacency), "(no error)");

  // A frame whose checksum matches but whose bytes are not one BJData value.
  const std::string garbage = "[$D#i";
  const std::string garbage_frame = little_endian_bytes(garbage.size(), 8) + garbage +
                                    little_endian_bytes(reference_crc32(garbage), 4);
  EXPECT_EQ(read_error(start + garbage_frame).rfind(at_patch + ": not valid BJData: ", 0), 0u)
      << read_error(start + garbage_frame);
}

// A well-framed document nested a million deep is refused before nlohmann's BJData reader,
// which recurses once per level, would overflow the stack; one level below the schema's
// deepest (the adjacency's boundary objects) is refused as well.
TEST(NativeBinary, DeepNestingIsRefusedWithoutRecursion) {
  const std::string signature("\x89MSPB\r\n\x1a", kSignatureSize);
  const std::string brackets(1'000'000, '[');
  const std::string deep_frame = little_endian_bytes(brackets.size(), 8) + brackets +
                                 little_endian_bytes(reference_crc32(brackets), 4);
  EXPECT_EQ(read_error(signature + deep_frame),
            "bad.mspb: the header at byte 8: objects and arrays nested deeper than 4 levels");

  const std::string empty = binary_of(PatchSet{}, "");
  const std::vector<Frame> frames = frames_of(empty);
  const std::string header = empty.substr(0, frames[1].offset);
  const Json boundary = {{"patch", 0}, {"side", "east"}};
  const Json five_deep = {
      {"adjacency", {{{"a", {{"patch", {0}}, {"side", "east"}}}, {"b", boundary}}}}};
  EXPECT_EQ(read_error(header + frame_bytes(five_deep)),
            "bad.mspb: the adjacency at byte " + std::to_string(frames[1].offset) +
                ": objects and arrays nested deeper than 4 levels");
}

}  // namespace
}  // namespace meshspline::io
