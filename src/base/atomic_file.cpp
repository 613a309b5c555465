#include "base/atomic_file.hpp"

#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include "meshspline/error.hpp"

namespace meshspline::base {

namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  std::random_device device;
  std::filesystem::path tmp = path;
  tmp += ".tmp-" + std::to_string(device());
  return tmp;
}

}  // namespace

void require_output_folder(const std::filesystem::path& path) {
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError("cannot write '" + path.string() + "': it is a folder (give a file name)");
  if (std::filesystem::is_directory(folder, error)) return;
  throw InputError("cannot write '" + path.string() + "': " +
                   (std::filesystem::exists(folder, error)
                        ? "'" + folder.string() + "' is not a folder"
                        : "folder '" + folder.string() + "' does not exist"));
}

void require_output_is_not_input(const std::filesystem::path& output,
                                 const std::filesystem::path& input) {
  std::error_code error;
  if (std::filesystem::equivalent(output, input, error))
    throw InputError("cannot write '" + output.string() + "': it is the input file '" +
                     input.string() + "' (choose another output name)");
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write, bool binary) {
  require_output_folder(path);
  const std::filesystem::path tmp = temporary_beside(path);
  try {
    {
      std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
      if (!out) throw InputError("cannot write '" + path.string() + "' (is the folder writable?)");
      write(out);
      out.flush();
      if (!out) throw InputError("writing '" + path.string() + "' failed (disk full?)");
    }
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

}  // namespace meshspline::base
