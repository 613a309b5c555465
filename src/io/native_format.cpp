#include "io/native_format.hpp"

#include <istream>
#include <ostream>

#include "io/native_patches.hpp"
#include "io/native_schema.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {

// Streamed a few patches at a time, so that only their JSON is in memory; the bytes are those
// of dumping the whole document at once (keys in this order, no spaces).
void write_native(std::ostream& out, const PatchSource& patches, const std::string& source) {
  std::string header = native_header(patches.method(), source).dump();
  header.pop_back();
  out << header << R"(,"patches":[)";
  write_encoded_patches(
      patches, [](const Patch& patch, std::size_t i) { return patch_to_json(patch, i).dump(); },
      [&](const std::string& text, std::size_t i) { out << (i == 0 ? "" : ",") << text; });
  out << R"(],"adjacency":[)";
  const std::vector<PatchAdjacency>& adjacency = patches.adjacency();
  for (std::size_t i = 0; i < adjacency.size(); ++i)
    out << (i == 0 ? "" : ",") << adjacency_to_json(adjacency[i]).dump();
  out << "]}\n";
}

void write_native(std::ostream& out, const PatchSet& patch_set, const std::string& source) {
  write_native(out, PatchSetSource(patch_set), source);
}

NativeDocument read_native(std::istream& in, const std::string& file_name) {
  NativeJson json;
  try {
    json = NativeJson::parse(in);
  } catch (const NativeJson::exception& e) {  // syntax errors and numbers beyond the double range
    throw InputError(file_name + ": not valid JSON: " + e.what());
  }
  const JsonNode root(json, "", file_name);
  root.expect_fields({"format", "version", "method", "source", "patches", "adjacency"});
  check_format_and_version(root);

  NativeDocument document;
  document.patch_set.method = root.field("method").string();
  document.source = root.field("source").string();
  const JsonNode patches = root.field("patches");
  document.patch_set.patches.reserve(patches.array_size());
  for (std::size_t i = 0; i < patches.array_size(); ++i)
    document.patch_set.patches.push_back(patch_from_json(patches.element(i)));
  const JsonNode adjacency = root.field("adjacency");
  for (std::size_t i = 0; i < adjacency.array_size(); ++i)
    document.patch_set.adjacency.push_back(
        adjacency_from_json(adjacency.element(i), document.patch_set.patches.size()));
  return document;
}

}  // namespace meshspline::io
