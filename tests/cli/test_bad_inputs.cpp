// Every unreadable file of tests/data/bad: non-zero exit, exactly one line on stderr, and that
// line names the problem and where.
#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/bad_inputs.hpp"
#include "run_cli.hpp"

namespace meshspline {
namespace {

void expect_one_line_error(const std::string& mesh, const std::vector<std::string>& parts) {
  const test::CliResult r = test::run_cli("info '" + mesh + "'");
  EXPECT_EQ(r.status, 1) << mesh;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("meshspline: error: ", 0), 0u) << r.err;
  for (const std::string& part : parts) {
    EXPECT_NE(r.err.find(part), std::string::npos)
        << mesh << ": '" << r.err << "' lacks '" << part << "'";
  }
}

TEST(CliBadInputs, EachUnreadableFile) {
  for (const test::BadInput& input : test::unreadable_inputs()) {
    expect_one_line_error(std::string(MESHSPLINE_TEST_DATA) + "/bad/" + input.file,
                          input.message_parts);
  }
}

TEST(CliBadInputs, TenMillionDigitNumber) {
  const std::filesystem::path path = test::cli_scratch_dir() / "huge.obj";
  std::ofstream(path) << test::huge_number_obj();
  expect_one_line_error(path.string(), {"huge.obj:1:", "out of the range of a double"});
}

TEST(CliBadInputs, MissingFile) {
  expect_one_line_error("/nonexistent/mesh.obj", {"/nonexistent/mesh.obj: no such file"});
}

}  // namespace
}  // namespace meshspline
