#pragma once
// The document structure shared by both encodings of the native format, JSON text (.msp) and
// BJData binary (.mspb): the JSON values of a patch and an adjacency entry, and a validating
// view that names every bad value by its JSON pointer. Schema: docs/native-format.md.
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "meshspline/patch_set.hpp"

namespace meshspline::io {

inline constexpr const char* kNativeFormatName = "meshspline-patchset";
inline constexpr int kNativeFormatVersion = 1;

using NativeJson = nlohmann::ordered_json;

// The fields "format", "version", "method", "source", in this order; bytes of `source` (a file
// path) that are not UTF-8 become U+FFFD.
NativeJson native_header(const std::string& method, const std::string& source);

// Throws InputError for a patch without a surface (default-constructed); `index` names it.
NativeJson patch_to_json(const Patch& patch, std::size_t index);

NativeJson adjacency_to_json(const PatchAdjacency& adjacency);

// A JSON value together with its JSON pointer, so that every error names where it is:
// InputError "<file>: <pointer>: <problem>".
class JsonNode {
 public:
  JsonNode(const NativeJson& value, std::string pointer, const std::string& file)
      : value_(value), pointer_(std::move(pointer)), file_(file) {}

  [[noreturn]] void fail(const std::string& problem) const;

  JsonNode field(const std::string& key) const;
  bool has_field(const std::string& key) const {
    return value_.is_object() && value_.contains(key);
  }
  JsonNode element(std::size_t i) const;
  // Fails on any field not in `keys`.
  void expect_fields(std::initializer_list<const char*> keys) const;
  std::size_t array_size() const;
  std::size_t array_size(std::size_t expected) const;
  std::string string() const;
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  double number() const;
  std::vector<double> numbers() const;
  bool is_null() const { return value_.is_null(); }

 private:
  const NativeJson& value_;
  std::string pointer_;
  const std::string& file_;
};

// Checks "format" and "version" of a header or whole document.
void check_format_and_version(const JsonNode& root);

// Validates one patch object (knots, counts, ids; the B-spline constructor's own checks,
// including finiteness, reported at the patch's pointer).
Patch patch_from_json(const JsonNode& node);

// Validates one adjacency entry against the number of patches.
PatchAdjacency adjacency_from_json(const JsonNode& node, std::size_t patch_count);

}  // namespace meshspline::io
