// base::write_file_atomically: a failed write leaves neither a partial file nor a temporary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "base/atomic_file.hpp"

namespace meshspline::base {
namespace {

// One folder per test: ctest runs the tests of this file in parallel processes.
std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::temp_directory_path() / "meshspline_base_tests" /
                   ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int entries(const std::filesystem::path& dir) {
  int count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++count;
  return count;
}

TEST(AtomicFile, WritesTheWholeFile) {
  const auto dir = scratch_dir();
  write_file_atomically(dir / "out.txt", [](std::ostream& out) { out << "first\nsecond\n"; });
  EXPECT_EQ(contents(dir / "out.txt"), "first\nsecond\n");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicFile, AFailedWriteKeepsTheOldFileAndNoTemporary) {
  const auto dir = scratch_dir();
  write_file_atomically(dir / "out.txt", [](std::ostream& out) { out << "old"; });
  EXPECT_THROW(write_file_atomically(dir / "out.txt",
                                     [](std::ostream& out) {
                                       out << "half of the new";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(contents(dir / "out.txt"), "old");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicFile, AFailedFirstWriteLeavesNothing) {
  const auto dir = scratch_dir();
  EXPECT_THROW(write_file_atomically(
                   dir / "new.bin",
                   [](std::ostream& out) {
                     out << "partial";
                     throw std::runtime_error("writer failed");
                   },
                   true),
               std::runtime_error);
  EXPECT_EQ(entries(dir), 0);
}

}  // namespace
}  // namespace meshspline::base
