#include "meshspline/result_io.hpp"

#include "io/read_result.hpp"
#include "io/write_result.hpp"

namespace meshspline {

const std::vector<std::string>& result_file_extensions() {
  return io::supported_export_extensions();
}

void write_result(const PatchSet& patches, const std::filesystem::path& path,
                  const ResultFileOptions& options) {
  io::ExportOptions export_options;
  export_options.source = options.source;
  export_options.tessellation.samples = options.samples;
  export_options.tessellation.chord_tolerance = options.chord_tolerance;
  export_options.ascii = options.ascii;
  io::write_result(patches, path, export_options);
}

PatchSet read_result(const std::filesystem::path& path) {
  return io::read_result(path);
}

}  // namespace meshspline
