// The CLI's error contract for refused command lines: exit status 1, nothing on stdout (refused
// before any work) and exactly one line on stderr, "meshspline: error: <what>", naming the
// option or file at fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "run_cli.hpp"

namespace meshspline {
namespace {

const std::string kTorus = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/torus_10x8.obj";
const std::string kBall = std::string(MESHSPLINE_TEST_DATA) + "/hex/ball.vtk";

void expect_refused(const std::string& args, const std::vector<std::string>& parts) {
  const test::CliResult r = test::run_cli(args);
  EXPECT_EQ(r.status, 1) << args;
  EXPECT_EQ(r.out, "") << args;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  EXPECT_EQ(r.err.rfind("meshspline: error: ", 0), 0u) << args << ": " << r.err;
  for (const std::string& part : parts)
    EXPECT_NE(r.err.find(part), std::string::npos)
        << args << ": '" << r.err << "' lacks '" << part << "'";
}

TEST(CliErrorContract, UsageErrorsAreOneLineAndExitOne) {
  expect_refused("build '" + kTorus + "' -o out.msp --threads abc",
                 {"--threads = abc", "meshspline build --help"});
  expect_refused("build '" + kTorus + "'", {"--output is required", "meshspline build --help"});
  expect_refused("hex '" + kBall + "' -o out.vtk --order 5",
                 {"--order: Value 5 not in range 1 to 4", "meshspline hex --help"});
  expect_refused("", {"A subcommand is required", "meshspline --help"});
}

TEST(CliErrorContract, HelpAndVersionStillPrintAndExitZero) {
  const test::CliResult help = test::run_cli("build --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--tangent-length"), std::string::npos) << help.out;
  EXPECT_EQ(help.err, "");
  const test::CliResult version = test::run_cli("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("meshspline ", 0), 0u) << version.out;
}

// An option of another method is refused, whatever its value, naming the methods that take it.
TEST(CliErrorContract, BuildRefusesOptionsOfOtherMethods) {
  const std::string points = std::string(MESHSPLINE_TEST_DATA) + "/corpus/scattered/franke100.xy";
  const std::string out = " -o '" + (test::cli_scratch_dir() / "r.msp").string() + "'";
  const std::pair<std::string, std::string> cases[] = {
      // {input and options, error}
      {kTorus + "' --method biquartic --tangents bogus",
       "--tangents is an option of --method g2 and g1 only, not of biquartic"},
      {kTorus + "' --tangent-length chord --method idw",
       "--tangent-length is an option of --method g2 and g1 only, not of idw"},
      {kTorus + "' --method biquartic --interior coons",
       "--interior is an option of --method g2 and g1 only, not of biquartic"},
      {kTorus + "' --triangulation foo",
       "--triangulation is an option of --method ct only, not of g2"},
      {kTorus + "' --method g1 --fit-tol -1",
       "--fit-tol is an option of --method idw only, not of g1"},
      {kTorus + "' --faces x.obj", "--faces is an option of --method ct only, not of g2"},
      {kTorus + "' --method bicubic --mode height --resample 4",
       "--mode is an option of --method ct only, not of bicubic"},
      {points + "' --tangents classic",
       "--tangents is an option of --method g2 and g1 only, not of ct"},
      {kTorus + "' --method g3 --tangents classic",
       "--method 'g3' is not known (available: g2, g1, biquartic, bicubic, idw, ct)"}};
  for (const auto& [options, error] : cases) expect_refused("build '" + options + out, {error});
}

// check --samples is capped (10^7 ran for minutes); the cap itself is accepted.
TEST(CliErrorContract, CheckSamplesCapped) {
  const std::string cube = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cube.obj";
  const std::string result = (test::cli_scratch_dir() / "cube.msp").string();
  ASSERT_EQ(test::run_cli("build '" + cube + "' -o '" + result + "'").status, 0);
  expect_refused("check '" + result + "' --samples 10000000",
                 {"--samples must be at most 4097, got 10000000"});
  const test::CliResult cap = test::run_cli("check '" + result + "' --samples 4097");
  EXPECT_EQ(cap.status, 0) << cap.err;
  EXPECT_NE(cap.out.find("4097 samples per boundary"), std::string::npos) << cap.out;
}

// The cube with its corner (1, -1, -1) given twice (lines 5 and 8, the second x + gap), and the
// faces 5 6 7 8 and 5 8 4 1 using both: the edge 8 - 5 has length gap (0, or 1e-13 < 1e-12 D).
// Every mesh method refuses it by the face and both vertices, not by a symptom (g2 named a
// T-corner, bicubic built 27 folded patches).
TEST(CliErrorContract, BuildRefusesZeroLengthEdges) {
  for (const char* x : {"1", "1.0000000000001"}) {
    const std::filesystem::path mesh = test::cli_scratch_dir() / "zero_length_edge.obj";
    std::ofstream(mesh) << "v -1 -1 -1\nv -1 1 -1\nv -1 1 1\nv -1 -1 1\nv 1 -1 -1\nv 1 1 -1\n"
                        << "v 1 1 1\nv " << x << " -1 -1\n"
                        << "f 4 3 2 1\nf 5 6 7 8\nf 5 8 4 1\nf 2 3 7 6\nf 2 6 5 1\nf 4 8 7 3\n";
    for (const char* method : {"g2", "g1", "biquartic", "bicubic", "idw"})
      expect_refused("build '" + mesh.string() + "' --method " + method + " -o '" +
                         (test::cli_scratch_dir() / "r.msp").string() + "'",
                     {mesh.string() + ": face 1 (line 10) has an edge of zero length: vertex 7 "
                                      "(line 8) and vertex 4 (line 5) (counted from 0) are ",
                      std::string(x) == "1" ? "both at (1, -1, -1)"
                                            : "e-14 apart at (1.0000000000001, -1, -1), within "
                                              "1e-12 of the bounding-box diagonal 3.46"});
  }
}

// Every command that writes checks its output's extension and folder before reading its input.
TEST(CliErrorContract, OutputPathRefusedBeforeTheWork) {
  const std::filesystem::path dir = test::cli_scratch_dir();
  const std::string result = (dir / "torus.msp").string();
  ASSERT_EQ(test::run_cli("build '" + kTorus + "' -o '" + result + "'").status, 0);
  const std::string file = (dir / "a_file").string();
  std::ofstream(file) << "not a folder\n";
  const std::string missing = (dir / "missing").string();

  expect_refused(
      "build '" + kTorus + "' -o '" + missing + "/r.mspb'",
      {"cannot write '" + missing + "/r.mspb': folder '" + missing + "' does not exist"});
  expect_refused("build '" + kTorus + "' -o '" + file + "/r.step'",
                 {"cannot write '" + file + "/r.step': '" + file + "' is not a folder"});
  expect_refused("build '" + kTorus + "' -o '" + (dir / "r.stl").string() + "'",
                 {"unknown extension '.stl' (supported: .msp, .mspb,"});
  expect_refused("report '" + result + "' --mesh '" + kTorus + "' -o '" + file + "'",
                 {"cannot write the report into '" + file + "': '" + file + "' is not a folder"});
  expect_refused("report '" + result + "' --mesh '" + kTorus + "' -o '" + file + "/sub'",
                 {"'" + file + "' is not a folder"});
  expect_refused("report '" + result + "' --mesh '" + kTorus + "' -o '" + missing + ".html'",
                 {"'" + missing + ".html' names a page: give a folder (-o " + missing + ")"});
  expect_refused("render '" + result + "' -o '" + (dir / "r.jpg").string() + "'",
                 {"r.jpg: output must be .png"});
  const std::string in_missing = " '" + missing + "/r";
  for (const std::string& command :
       {"build '" + kTorus + "' --method biquartic -o" + in_missing + ".obj'",
        "export '" + result + "' -o" + in_missing + ".iges'",
        "render '" + result + "' -o" + in_missing + ".png'",
        "sections '" + result + "' --z 0 --csv" + in_missing + ".csv'",
        "hex '" + kBall + "' -o" + in_missing + ".vtk'",
        "check '" + result + "' --json" + in_missing + ".json'",
        "info '" + kTorus + "' --json" + in_missing + ".json'",
        "fairness '" + result + "' --json" + in_missing + ".json'",
        "distance '" + result + "' --torus 0 0 0 1 0.5 --json" + in_missing + ".json'"})
    expect_refused(command, {"folder '" + missing + "' does not exist"});
  EXPECT_FALSE(std::filesystem::exists(missing));
  expect_refused("build '" + kTorus + "' -o '" + dir.string() + "'",
                 {"cannot write '" + dir.string() + "': it is a folder"});
}

// A command never writes its result over its input, by name or through a link.
TEST(CliErrorContract, OutputThatIsTheInputIsRefused) {
  const std::filesystem::path dir = test::cli_scratch_dir() / "output-is-input";
  std::filesystem::create_directories(dir);
  const std::filesystem::path mesh = dir / "torus.obj", link = dir / "link.obj";
  std::filesystem::copy_file(kTorus, mesh, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(link);
  std::filesystem::create_symlink(mesh, link);
  const std::string before = test::slurp(mesh);
  const std::string result = (dir / "torus.msp").string();
  ASSERT_EQ(test::run_cli("build '" + mesh.string() + "' -o '" + result + "'").status, 0);
  for (const auto& [command, input] : std::vector<std::pair<std::string, std::string>>{
           {"build '" + mesh.string() + "' -o '" + mesh.string() + "'", mesh.string()},
           {"build '" + link.string() + "' --method biquartic -o '" + mesh.string() + "'",
            link.string()},
           {"repair '" + mesh.string() + "' -o '" + link.string() + "'", mesh.string()},
           {"export '" + result + "' -o '" + result + "'", result}})
    expect_refused(command, {"it is the input file '" + input + "'"});
  EXPECT_EQ(test::slurp(mesh), before);
}

}  // namespace
}  // namespace meshspline
