#pragma once
// The native result format: a versioned document holding a PatchSet exactly, in two encodings
// of the same structure. .msp is one JSON text document, every double written as its shortest
// round-trip decimal; .mspb is a sequence of checksummed BJData documents (a header, one per
// patch, the adjacency), every double stored as its 8 bytes. Schema: docs/native-format.md.
#include <iosfwd>
#include <string>

#include "meshspline/patch_set.hpp"
#include "meshspline/patch_source.hpp"

namespace meshspline::io {

struct NativeDocument {
  PatchSet patch_set;
  std::string source;  // input file the result was built from
};

// Non-finite values cannot occur: BSplineSurface rejects them when built (naming the control
// point). Throws InputError for a patch without a surface (default-constructed). Both writers
// ask for one patch at a time and hold only its document; the PatchSet overloads write the
// same bytes through PatchSetSource.
void write_native(std::ostream& out, const PatchSource& patches, const std::string& source);
void write_native_binary(std::ostream& out, const PatchSource& patches, const std::string& source);
void write_native(std::ostream& out, const PatchSet& patch_set, const std::string& source);
void write_native_binary(std::ostream& out, const PatchSet& patch_set, const std::string& source);

// Validates the whole document; throws InputError "<file_name>: <JSON pointer>: <problem>".
NativeDocument read_native(std::istream& in, const std::string& file_name);
// Also names the byte offset of the document a problem is in, and refuses a truncated file,
// a document whose checksum does not match (a corrupt byte) and bytes after the end.
NativeDocument read_native_binary(std::istream& in, const std::string& file_name);

}  // namespace meshspline::io
