// build --normals auto | file | estimated: dangling OBJ normal indices, a flipped file normal, and
// the estimated policy equal to the build of the same mesh without normals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"

namespace meshspline {
namespace {

using test::cli_scratch_dir;
using test::CliResult;
using test::run_cli;
using test::slurp;

// A cube (corners at +-1) whose faces name normals: `normals` is the `vn` block (may be empty),
// `corner` the normal index written after each corner's vertex index.
std::filesystem::path write_cube(const std::string& name, const std::string& normals,
                                 bool with_normal_indices) {
  const std::filesystem::path path = cli_scratch_dir() / name;
  std::ofstream out(path);
  out << "v -1 -1 -1\nv -1 1 -1\nv -1 1 1\nv -1 -1 1\nv 1 -1 -1\nv 1 1 -1\nv 1 1 1\nv 1 -1 1\n"
      << normals;
  const int faces[6][4] = {{4, 3, 2, 1}, {5, 6, 7, 8}, {5, 8, 4, 1},
                           {2, 3, 7, 6}, {2, 6, 5, 1}, {4, 8, 7, 3}};
  for (const auto& face : faces) {
    out << 'f';
    for (const int v : face)
      out << ' ' << v << (with_normal_indices ? "//" + std::to_string(v) : "");
    out << '\n';
  }
  return path;
}

// The diagonals, with the one at vertex 6 (the 7th, line 15) flipped.
const std::string kFlippedNormals =
    "vn -1 -1 -1\nvn -1 1 -1\nvn -1 1 1\nvn -1 -1 1\nvn 1 -1 -1\nvn 1 1 -1\nvn -1 -1 -1\n"
    "vn 1 -1 1\n";

CliResult build(const std::filesystem::path& in, const std::string& method,
                const std::string& policy, const std::filesystem::path& out) {
  return run_cli("build '" + in.string() + "' --method " + method +
                 (policy.empty() ? "" : " --normals " + policy) + " -o '" + out.string() + "'");
}

TEST(BuildNormalsCli, DanglingNormalIndicesUnderEachPolicy) {
  const std::filesystem::path in = write_cube("dangling.obj", "", true);
  const std::string message =
      in.string() + ":9: face corner 1 refers to normal 4, but 0 normals are defined";
  for (const std::string method : {"g2", "biquartic"}) {
    const std::filesystem::path out = cli_scratch_dir() / (method + ".msp");
    const CliResult automatic = build(in, method, "", out);
    ASSERT_EQ(automatic.status, 0) << automatic.err;
    EXPECT_NE(automatic.err.find("meshspline: warning: 24 face corners name normals the file does "
                                 "not define (" +
                                 message + "), so every normal is estimated\n"),
              std::string::npos)
        << automatic.err;
    const CliResult file = build(in, method, "file", out);
    EXPECT_EQ(file.status, 1);
    EXPECT_EQ(file.err, "meshspline: error: " + message + "\n");
    const CliResult estimated = build(in, method, "estimated", out);
    ASSERT_EQ(estimated.status, 0) << estimated.err;
    EXPECT_EQ(estimated.err.find("normal"), std::string::npos) << estimated.err;
  }
}

TEST(BuildNormalsCli, AFlippedFileNormalIsReplacedUnderAutoAndRefusedUnderFile) {
  const std::filesystem::path in = write_cube("flipped.obj", kFlippedNormals, true);
  const std::filesystem::path out = cli_scratch_dir() / "r.msp";
  const CliResult automatic = build(in, "biquartic", "auto", out);
  ASSERT_EQ(automatic.status, 0) << automatic.err;
  EXPECT_NE(automatic.err.find("meshspline: warning: the file's normal is not used at 1 of 8 "
                               "vertices, estimated there instead: vertex 6 (line 7) is 125.26"),
            std::string::npos)
      << automatic.err;
  const CliResult file = build(in, "biquartic", "file", out);
  EXPECT_EQ(file.status, 1);
  EXPECT_NE(file.err.find("the normal at vertex 6 (counted from 0) is 125.26"), std::string::npos)
      << file.err;
  EXPECT_NE(build(in, "g2", "file", out).status, 0);
  EXPECT_EQ(build(in, "g2", "auto", out).status, 0);
}

// The same .msp bytes as the mesh without normals, but for the source file named in the header.
TEST(BuildNormalsCli, EstimatedIgnoresTheFileNormals) {
  const std::filesystem::path with = write_cube("with.obj", kFlippedNormals, true);
  const std::filesystem::path without = write_cube("without.obj", "", false);
  for (const std::string method : {"g2", "bicubic"}) {
    const std::filesystem::path a = cli_scratch_dir() / (method + "_with.msp");
    const std::filesystem::path b = cli_scratch_dir() / (method + "_without.msp");
    ASSERT_EQ(build(with, method, "estimated", a).status, 0);
    ASSERT_EQ(build(without, method, "", b).status, 0);
    std::string result = slurp(a);
    const std::size_t source = result.find(with.string());
    ASSERT_NE(source, std::string::npos);
    EXPECT_EQ(result.replace(source, with.string().size(), without.string()), slurp(b)) << method;
  }
}

TEST(BuildNormalsCli, UnknownPolicyAndOtherMethodsAreRefused) {
  const std::filesystem::path in = write_cube("cube.obj", "", false);
  const std::filesystem::path out = cli_scratch_dir() / "r.msp";
  const CliResult unknown = build(in, "g2", "given", out);
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.err.find("--normals must be auto, file or estimated, not 'given'"),
            std::string::npos)
      << unknown.err;
  const CliResult ct = build(in, "ct", "auto", out);
  EXPECT_EQ(ct.status, 1);
  EXPECT_NE(ct.err.find("--normals is an option of --method g2 and g1 and biquartic and bicubic "
                        "and idw only"),
            std::string::npos)
      << ct.err;
}

}  // namespace
}  // namespace meshspline
