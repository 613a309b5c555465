#pragma once
// Result files, the format chosen by the extension: .msp / .mspb (native JSON text / binary,
// exact, with adjacency; docs/native-format.md), .step/.stp (STEP AP214) and .igs/.iges (IGES 5.3),
// which hold every patch exactly, and .obj/.ply, triangle meshes sampled from the patches (write
// only). Every file is written to a temporary name and renamed, so a failure leaves no file.
#include <filesystem>
#include <string>
#include <vector>

#include "meshspline/patch_set.hpp"
#include "meshspline/patch_source.hpp"

namespace meshspline {

struct ResultFileOptions {
  std::string source;  // input file name, recorded in the file's header
  // .obj / .ply: a samples x samples grid of vertices per patch (>= 2) or, with samples 0, as
  // many as a chord tolerance > 0 (a length in model units) needs.
  int samples = 9;
  double chord_tolerance = 0;
  bool ascii = false;  // .ply only (default binary little-endian)
};

// ".msp", ".mspb", ".step", ".stp", ".igs", ".iges", ".obj", ".ply"
const std::vector<std::string>& result_file_extensions();

// Throws InputError for an unknown extension (listing the supported ones), invalid options or
// a file that cannot be written.
void write_result(const PatchSet& patches, const std::filesystem::path& path,
                  const ResultFileOptions& options = {});

// .msp or .mspb only, asking the source for a few patches at a time (never all held): the bytes
// the PatchSet overload writes for the same patches. The other formats need every patch at once:
// for them this throws InputError; collect the patches into a PatchSet and write that.
void write_result(const PatchSource& patches, const std::filesystem::path& path,
                  const ResultFileOptions& options = {});

// .msp, .mspb, .step/.stp, .igs/.iges; from STEP and IGES the B-spline faces as stored, without
// adjacency. Throws InputError for an unreadable file, an unknown extension or invalid content.
PatchSet read_result(const std::filesystem::path& path);

}  // namespace meshspline
