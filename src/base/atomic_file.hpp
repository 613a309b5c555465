#pragma once
// Output files are written to a temporary name beside the target and renamed into place,
// so that a failure part-way never leaves a partial file behind.
#include <filesystem>
#include <functional>
#include <ostream>

namespace meshspline::base {

// Calls write(stream) on a temporary file in the target's folder, then renames it to path.
// If write throws, or the stream fails, the temporary is removed and the error rethrown;
// an existing file at path is left untouched.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write, bool binary = false);

}  // namespace meshspline::base
