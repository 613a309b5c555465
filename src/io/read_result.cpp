#include "io/read_result.hpp"

#include <fstream>

#include "io/cad_exchange.hpp"
#include "io/native_format.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {

PatchSet read_result(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".msp" || extension == ".mspb") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open '" + path.string() + "' for reading");
    return extension == ".msp" ? read_native(in, path.string()).patch_set
                               : read_native_binary(in, path.string()).patch_set;
  }
  if (extension == ".step" || extension == ".stp" || extension == ".igs" || extension == ".iges")
    return read_cad(path);
  throw InputError("cannot read results from '" + path.string() +
                   "': unknown extension (supported: .msp, .mspb, .step, .stp, .igs, .iges)");
}

}  // namespace meshspline::io
