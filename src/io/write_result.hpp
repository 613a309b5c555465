#pragma once
// Writes a result, choosing the writer from the output file's extension: .msp / .mspb (native,
// JSON text / binary), .step/.stp (STEP AP214), .igs/.iges (IGES 5.3), .obj, .ply
// (tessellations). Every writer goes through a temporary file that is renamed into place: a
// failure leaves no file.
#include <filesystem>
#include <string>
#include <vector>

#include "io/tessellation.hpp"
#include "meshspline/patch_set.hpp"
#include "meshspline/patch_source.hpp"

namespace meshspline::io {

struct ExportOptions {
  std::string source;                // input file name, recorded in the output's header
  TessellationOptions tessellation;  // .obj / .ply only
  bool ascii = false;                // .ply only (default binary little-endian)
};

// ".msp", ".mspb", ".step", ".stp", ".igs", ".iges", ".obj", ".ply"
const std::vector<std::string>& supported_export_extensions();

// Throws the InputError write_result throws for path's extension (unknown: the supported ones are
// listed) or folder (missing, not a folder), so that a command can refuse path before any work.
void require_result_path(const std::filesystem::path& path);

// Throws InputError for an unknown extension (listing the supported ones) or any failure.
// .obj / .ply sample `exact` instead of the B-splines when given (tessellate).
void write_result(const PatchSet& patch_set, const std::filesystem::path& path,
                  const ExportOptions& options, const PatchEvaluator& exact = {});

// .msp or .mspb: the formats written from a PatchSource without holding its patches (the
// others need a PatchSet: OpenCASCADE and the tessellation hold the whole model anyway).
bool is_native_extension(const std::filesystem::path& path);

// .msp / .mspb, asking the source for one patch at a time: the bytes write_result writes for
// the same patches in a PatchSet. Throws InputError for another extension or any failure.
void write_native_result(const PatchSource& patches, const std::filesystem::path& path,
                         const ExportOptions& options);

}  // namespace meshspline::io
