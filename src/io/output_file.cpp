#include "io/output_file.hpp"

#include "base/atomic_file.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {

void write_output_file(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& write, bool binary) {
  try {
    base::write_file_atomically(path, write, binary);
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError("cannot write '" + path.string() + "': " + e.code().message());
  }
}

}  // namespace meshspline::io
