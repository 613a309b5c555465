#include "io/write_result.hpp"

#include <algorithm>

#include "base/atomic_file.hpp"
#include "io/cad_exchange.hpp"
#include "io/mesh_files.hpp"
#include "io/native_format.hpp"
#include "io/output_file.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {

namespace {

std::string header_comment(const PatchSet& set, const ExportOptions& options) {
  return "meshspline result, method " + set.method + ", from " + options.source + ", " +
         std::to_string(set.patches.size()) + " patches";
}

CadHeader cad_header(const ExportOptions& options) {
  const std::string stem = std::filesystem::path(options.source).stem().string();
  return {stem.empty() ? "meshspline result" : stem, options.source};
}

}  // namespace

bool is_native_extension(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".msp" || extension == ".mspb";
}

const std::vector<std::string>& supported_export_extensions() {
  static const std::vector<std::string> extensions = {".msp", ".mspb", ".step", ".stp",
                                                      ".igs", ".iges", ".obj",  ".ply"};
  return extensions;
}

void require_result_path(const std::filesystem::path& path) {
  base::require_output_folder(path);
  const std::vector<std::string>& supported = supported_export_extensions();
  const std::string extension = path.extension().string();
  if (std::find(supported.begin(), supported.end(), extension) == supported.end()) {
    std::string list;
    for (const std::string& e : supported) list += (list.empty() ? "" : ", ") + e;
    throw InputError("cannot write '" + path.string() + "': unknown extension '" + extension +
                     "' (supported: " + list + ")");
  }
}

void write_result(const PatchSet& patch_set, const std::filesystem::path& path,
                  const ExportOptions& options, const PatchEvaluator& exact) {
  require_result_path(path);
  if (is_native_extension(path)) {
    write_native_result(PatchSetSource(patch_set), path, options);
    return;
  }
  const std::string extension = path.extension().string();
  if (extension == ".step" || extension == ".stp") {
    write_step(patch_set, path, cad_header(options));
  } else if (extension == ".igs" || extension == ".iges") {
    write_iges(patch_set, path, cad_header(options));
  } else if (extension == ".obj") {
    const Tessellation mesh = tessellate(patch_set, options.tessellation, exact);
    write_output_file(
        path, [&](std::ostream& out) { write_obj(out, mesh, header_comment(patch_set, options)); },
        false);
  } else {  // .ply
    const Tessellation mesh = tessellate(patch_set, options.tessellation, exact);
    write_output_file(
        path,
        [&](std::ostream& out) {
          write_ply(out, mesh, header_comment(patch_set, options), !options.ascii);
        },
        !options.ascii);
  }
}

void write_native_result(const PatchSource& patches, const std::filesystem::path& path,
                         const ExportOptions& options) {
  if (!is_native_extension(path))
    throw InputError("cannot write '" + path.string() + "' from a patch source: only .msp and " +
                     ".mspb are written one patch at a time; for '" + path.extension().string() +
                     "' collect the patches into a PatchSet and write that");
  const bool binary = path.extension() == ".mspb";
  write_output_file(
      path,
      [&](std::ostream& out) {
        if (binary)
          write_native_binary(out, patches, options.source);
        else
          write_native(out, patches, options.source);
      },
      binary);
}

}  // namespace meshspline::io
