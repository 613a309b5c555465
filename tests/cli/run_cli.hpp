#pragma once
// Runs the meshspline CLI binary and captures its exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace meshspline::test {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::filesystem::path cli_scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  // Per process, so that test runs of several build folders at once do not share files.
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "meshspline_cli_tests" /
                              std::to_string(::getpid()) /
                              (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// args is appended to the command line as is (quote paths with spaces yourself).
inline CliResult run_cli(const std::string& args) {
  const std::filesystem::path dir = cli_scratch_dir();
  const std::string command = std::string("'") + MESHSPLINE_CLI + "' " + args + " > '" +
                              (dir / "stdout").string() + "' 2> '" + (dir / "stderr").string() +
                              "'";
  const int raw = std::system(command.c_str());
  CliResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = slurp(dir / "stdout");
  result.err = slurp(dir / "stderr");
  return result;
}

}  // namespace meshspline::test
