#pragma once
// Paths of the test meshes and a scratch folder for files the tests write.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace meshspline::test {

inline std::filesystem::path corpus(const std::string& name) {
  return std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name;
}

inline std::filesystem::path bad(const std::string& name) {
  return std::filesystem::path(MESHSPLINE_TEST_DATA) / "bad" / name;
}

// A file under a folder unique to the running test, written with the given bytes.
inline std::filesystem::path scratch_file(const std::string& name, const std::string& bytes) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "meshspline_mesh_tests" /
                              (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::create_directories(dir);
  std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace meshspline::test
