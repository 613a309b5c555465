#pragma once
// Every export goes through base::write_file_atomically; this adds the io layer's error
// contract: any failure (stream, rename, a writer throwing) is an InputError naming the file.
#include <filesystem>
#include <functional>
#include <ostream>

namespace meshspline::io {

void write_output_file(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& write, bool binary);

}  // namespace meshspline::io
