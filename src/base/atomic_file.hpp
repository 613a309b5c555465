#pragma once
// Output files are written to a temporary name beside the target and renamed into place,
// so that a failure part-way never leaves a partial file behind.
#include <filesystem>
#include <functional>
#include <ostream>

namespace meshspline::base {

// Throws the InputError write_file_atomically throws when path's folder is missing or is not a
// folder, or path is a folder itself, so that a command can refuse its output path before doing
// any work.
void require_output_folder(const std::filesystem::path& path);

// Throws InputError when `output` is the file `input` (after links are resolved): a command
// refuses to write its result over what it reads.
void require_output_is_not_input(const std::filesystem::path& output,
                                 const std::filesystem::path& input);

// Calls write(stream) on a temporary file in the target's folder, then renames it to path.
// If write throws, or the stream fails, the temporary is removed and the error rethrown;
// an existing file at path is left untouched.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write, bool binary = false);

}  // namespace meshspline::base
