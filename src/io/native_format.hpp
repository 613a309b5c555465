#pragma once
// The native result format (.msp): a versioned JSON document holding a PatchSet exactly,
// every double written as its shortest round-trip decimal. Schema: docs/native-format.md.
#include <iosfwd>
#include <string>

#include "meshspline/patch_set.hpp"

namespace meshspline::io {

inline constexpr const char* kNativeFormatName = "meshspline-patchset";
inline constexpr int kNativeFormatVersion = 1;

struct NativeDocument {
  PatchSet patch_set;
  std::string source;  // input file the result was built from
};

// Non-finite values cannot occur: BSplineSurface rejects them when built (naming the control
// point). Throws InputError for a patch without a surface (default-constructed).
void write_native(std::ostream& out, const PatchSet& patch_set, const std::string& source);

// Validates the whole document; throws InputError "<file_name>: <JSON pointer>: <problem>".
NativeDocument read_native(std::istream& in, const std::string& file_name);

}  // namespace meshspline::io
