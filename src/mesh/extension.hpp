#pragma once
// The extension of a mesh file in lower case (".obj"), by which its format is chosen.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace meshspline::mesh {

inline std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace meshspline::mesh
