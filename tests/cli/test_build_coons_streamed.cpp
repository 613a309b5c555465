// meshspline build --method g2|g1 to .msp / .mspb makes each patch when asked (checked and
// written one or two at a time): its file must be the bytes of the patches built in this process
// and held (build_coons_surface, written by write_result), and the same for one and two threads,
// with the summary of the held command (to .obj).
#include <gtest/gtest.h>

#include <string>

#include "cli/run_cli.hpp"
#include "meshspline/result_io.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

// The summary without its seconds line (wall-clock times differ from run to run) and the line
// naming the output file.
std::string without_seconds(const std::string& summary) {
  std::string kept;
  std::size_t start = 0;
  while (start < summary.size()) {
    const std::size_t end = summary.find('\n', start);
    const std::string line = summary.substr(start, end - start);
    if (line.find("  seconds: ") != 0 && line.find(" patches written to ") == std::string::npos)
      kept += line + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return kept;
}

TEST(BuildCoonsStreamed, FilesEqualTheHeldBuildWithOneAndTwoThreads) {
  const std::string dir = test::cli_scratch_dir().string();
  for (const char* name : {"generated/cutcube.obj", "generated/torus_10x8_tri3quads.obj",
                           "real/catmark_toroidal_tet.obj"}) {
    const std::string mesh = test::corpus_path(name).string();
    for (const char* method : {"g2", "g1"}) {
      CoonsOptions options;  // the command's defaults
      options.continuity =
          std::string(method) == "g1" ? CoonsContinuity::kG1 : CoonsContinuity::kG2;
      const PatchSet held = test::build_corpus_coons(name, options).patches;
      // The summary of the held build (the checker on the PatchSet, degrees from its patches),
      // which the streamed command's must repeat.
      const test::CliResult held_run = test::run_cli("build '" + mesh + "' --method " + method +
                                                     " --samples 2 -o '" + dir + "/held.obj'");
      ASSERT_EQ(held_run.status, 0) << name << " " << method << ": " << held_run.err;
      const std::string held_summary = without_seconds(held_run.out);
      for (const char* extension : {".msp", ".mspb"}) {
        const std::string where = std::string(name) + " " + method + " " + extension;
        const std::string expected = dir + "/held" + extension;
        ResultFileOptions file_options;
        file_options.source = mesh;
        write_result(held, expected, file_options);
        ASSERT_FALSE(test::slurp(expected).empty()) << where;
        for (const char* threads : {"1", "2"}) {
          const std::string result = dir + "/result" + extension;
          const test::CliResult r = test::run_cli("build '" + mesh + "' --method " + method +
                                                  " --threads " + threads + " -o '" + result + "'");
          ASSERT_EQ(r.status, 0) << where << ": " << r.err;
          EXPECT_EQ(test::slurp(result), test::slurp(expected)) << where << ", threads " << threads;
          EXPECT_EQ(without_seconds(r.out), held_summary) << where << ", threads " << threads;
        }
        EXPECT_NE(held_summary.find(std::to_string(held.patches.size()) + " " + method +
                                    " Coons patches of degree"),
                  std::string::npos)
            << held_summary;
      }
    }
  }
}

TEST(BuildCoonsStreamed, ThreadsMustNotBeNegative) {
  const test::CliResult r =
      test::run_cli("build '" + test::corpus_path("generated/cube.obj").string() +
                    "' --threads -1 -o '" + (test::cli_scratch_dir() / "x.msp").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--threads must be 0 (all cores) or more, not -1"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace meshspline
