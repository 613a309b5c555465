#include "meshspline/result_io.hpp"

#include "io/read_result.hpp"
#include "io/write_result.hpp"

namespace meshspline {

const std::vector<std::string>& result_file_extensions() {
  return io::supported_export_extensions();
}

namespace {

io::ExportOptions export_options(const ResultFileOptions& options) {
  io::ExportOptions result;
  result.source = options.source;
  result.tessellation.samples = options.samples;
  result.tessellation.chord_tolerance = options.chord_tolerance;
  result.ascii = options.ascii;
  return result;
}

}  // namespace

void write_result(const PatchSet& patches, const std::filesystem::path& path,
                  const ResultFileOptions& options) {
  io::write_result(patches, path, export_options(options));
}

void write_result(const PatchSource& patches, const std::filesystem::path& path,
                  const ResultFileOptions& options) {
  io::write_native_result(patches, path, export_options(options));
}

PatchSet read_result(const std::filesystem::path& path) {
  return io::read_result(path);
}

}  // namespace meshspline
