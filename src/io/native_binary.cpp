// The .mspb encoding of the native format (docs/native-format.md): an 8-byte signature, then
// frames of [byte count n: 8 bytes little-endian][n bytes: one BJData document][CRC-32 of
// those n bytes: 4 bytes little-endian]. The documents are the header, one per patch, then
// the adjacency, each with the structure of the corresponding part of the .msp.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "io/native_format.hpp"
#include "io/native_patches.hpp"
#include "io/native_schema.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {

namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'M', 'S', 'P', 'B', '\r', '\n', 0x1a};

// Bytes read at a time, so that a corrupt byte count fails at the end of the file instead of
// allocating its value.
constexpr std::uint64_t kReadChunk = 1 << 20;

// Deepest nesting of the schema's documents (adjacency: object, array, entry, boundary).
constexpr int kMaxNesting = 4;

// nlohmann's DOM builder, refusing objects and arrays nested deeper than kMaxNesting: its
// BJData reader recurses once per level, so a hostile frame of a million '[' would overflow
// the stack (the JSON text parser does not recurse).
class NestingLimitedDom : public nlohmann::detail::json_sax_dom_parser<NativeJson> {
 public:
  explicit NestingLimitedDom(NativeJson& root) : json_sax_dom_parser(root) {}

  bool start_object(std::size_t size) {
    return ++depth_ <= kMaxNesting && json_sax_dom_parser::start_object(size);
  }
  bool start_array(std::size_t size) {
    return ++depth_ <= kMaxNesting && json_sax_dom_parser::start_array(size);
  }
  bool end_object() {
    --depth_;
    return json_sax_dom_parser::end_object();
  }
  bool end_array() {
    --depth_;
    return json_sax_dom_parser::end_array();
  }

 private:
  int depth_ = 0;
};

std::uint32_t checksum(const Bytes& bytes) {
  return static_cast<std::uint32_t>(crc32_z(crc32_z(0, nullptr, 0), bytes.data(), bytes.size()));
}

template <int kBytes>
std::string little_endian_bytes(std::uint64_t value) {
  std::string bytes(kBytes, '\0');
  for (int k = 0; k < kBytes; ++k) bytes[k] = static_cast<char>((value >> (8 * k)) & 0xff);
  return bytes;
}

// [byte count][BJData document][CRC-32], the frame of one document.
std::string frame(const NativeJson& document) {
  Bytes bytes;
  NativeJson::to_bjdata(document, bytes, /*use_size=*/true, /*use_type=*/true);
  std::string framed = little_endian_bytes<8>(bytes.size());
  framed.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  framed += little_endian_bytes<4>(checksum(bytes));
  return framed;
}

// Reads the frames in order, keeping the byte offset for the messages.
class FrameReader {
 public:
  FrameReader(std::istream& in, const std::string& file) : in_(in), file_(file) {}

  void read_signature() {
    std::array<char, kSignature.size()> bytes{};
    in_.read(bytes.data(), bytes.size());
    for (std::size_t k = 0; k < bytes.size(); ++k)
      if (static_cast<std::uint8_t>(bytes[k]) != kSignature[k])
        throw InputError(file_ + ": not a .mspb file (it does not start with the .mspb signature)");
    offset_ = bytes.size();
  }

  // The next document, parsed; `what` names it in messages ("patch 3 of 10").
  NativeJson read_document(const std::string& what) {
    document_offset_ = offset_;
    const std::uint64_t size = read_little_endian<8>(what);
    Bytes bytes;
    while (bytes.size() < size) {
      const std::uint64_t chunk = std::min<std::uint64_t>(size - bytes.size(), kReadChunk);
      const std::size_t start = bytes.size();
      bytes.resize(start + chunk);
      read_exactly(reinterpret_cast<char*>(bytes.data() + start), chunk, what);
    }
    if (read_little_endian<4>(what) != checksum(bytes))
      throw InputError(where(what) + ": checksum mismatch, the file is corrupt");
    NativeJson document;
    NestingLimitedDom dom(document);
    try {
      if (!NativeJson::sax_parse(bytes, &dom, NativeJson::input_format_t::bjdata))
        throw InputError(where(what) + ": objects and arrays nested deeper than " +
                         std::to_string(kMaxNesting) + " levels");
    } catch (const NativeJson::exception& e) {
      throw InputError(where(what) + ": not valid BJData: " + e.what());
    }
    return document;
  }

  void expect_end() {
    if (in_.peek() != std::char_traits<char>::eof())
      throw InputError(file_ + ": unexpected bytes after the adjacency, at byte " +
                       std::to_string(offset_));
  }

  // "<file>: <what> at byte <offset>", the prefix of every message about the current document.
  std::string where(const std::string& what) const {
    return file_ + ": " + what + " at byte " + std::to_string(document_offset_);
  }

 private:
  void read_exactly(char* data, std::uint64_t count, const std::string& what) {
    in_.read(data, static_cast<std::streamsize>(count));
    offset_ += static_cast<std::uint64_t>(in_.gcount());
    if (static_cast<std::uint64_t>(in_.gcount()) != count)
      throw InputError(where(what) + ": the file is truncated (it ends at byte " +
                       std::to_string(offset_) + ")");
  }

  template <int kBytes>
  std::uint64_t read_little_endian(const std::string& what) {
    std::array<char, kBytes> bytes{};
    read_exactly(bytes.data(), kBytes, what);
    std::uint64_t value = 0;
    for (int k = 0; k < kBytes; ++k)
      value |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(bytes[k])) << (8 * k);
    return value;
  }

  std::istream& in_;
  const std::string& file_;
  std::uint64_t offset_ = 0;
  std::uint64_t document_offset_ = 0;
};

}  // namespace

void write_native_binary(std::ostream& out, const PatchSource& patches, const std::string& source) {
  out.write(reinterpret_cast<const char*>(kSignature.data()), kSignature.size());
  NativeJson header = native_header(patches.method(), source);
  header["patch_count"] = patches.size();
  out << frame(header);
  write_encoded_patches(
      patches, [](const Patch& patch, std::size_t i) { return frame(patch_to_json(patch, i)); },
      [&](const std::string& framed, std::size_t) { out << framed; });
  NativeJson adjacency = NativeJson::array();
  for (const PatchAdjacency& a : patches.adjacency()) adjacency.push_back(adjacency_to_json(a));
  out << frame(NativeJson{{"adjacency", std::move(adjacency)}});
}

void write_native_binary(std::ostream& out, const PatchSet& patch_set, const std::string& source) {
  write_native_binary(out, PatchSetSource(patch_set), source);
}

NativeDocument read_native_binary(std::istream& in, const std::string& file_name) {
  FrameReader reader(in, file_name);
  reader.read_signature();

  const NativeJson header = reader.read_document("the header");
  const std::string header_label = reader.where("the header");
  const JsonNode root(header, "", header_label);
  root.expect_fields({"format", "version", "method", "source", "patch_count"});
  check_format_and_version(root);
  NativeDocument document;
  document.patch_set.method = root.field("method").string();
  document.source = root.field("source").string();
  const std::size_t patch_count = static_cast<std::size_t>(
      root.field("patch_count").integer(0, std::numeric_limits<std::int32_t>::max()));

  for (std::size_t i = 0; i < patch_count; ++i) {
    const std::string what = "patch " + std::to_string(i) + " of " + std::to_string(patch_count);
    const NativeJson patch = reader.read_document(what);
    const std::string label = reader.where(what);
    document.patch_set.patches.push_back(
        patch_from_json(JsonNode(patch, "/patches/" + std::to_string(i), label)));
  }

  const NativeJson adjacency = reader.read_document("the adjacency");
  const std::string adjacency_label = reader.where("the adjacency");
  const JsonNode adjacency_root(adjacency, "", adjacency_label);
  adjacency_root.expect_fields({"adjacency"});
  const JsonNode entries = adjacency_root.field("adjacency");
  for (std::size_t i = 0; i < entries.array_size(); ++i)
    document.patch_set.adjacency.push_back(adjacency_from_json(entries.element(i), patch_count));
  reader.expect_end();
  return document;
}

}  // namespace meshspline::io
