// build --check full|continuity|none: what the summary measures, never what is written (the
// same bytes at every level), and the option refused where it does not apply.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.hpp"

namespace meshspline::test {
namespace {

const std::string kTorus = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/torus_6x4.obj";

TEST(BuildCheckLevels, SummaryShrinksAndTheResultStaysTheSame) {
  const auto dir = cli_scratch_dir();
  for (const char* method : {"g2", "biquartic"}) {
    std::string bytes;
    for (const std::string level : {"full", "continuity", "none"}) {
      const std::string out = (dir / (level + ".mspb")).string();
      const CliResult r = run_cli("build '" + kTorus + "' --method " + method + " --check " +
                                  level + " -o '" + out + "'");
      ASSERT_EQ(r.status, 0) << method << " " << level << ": " << r.err;
      const bool continuity = r.out.find("continuity  G0 gap/D") != std::string::npos;
      const bool shape = r.out.find("shape: dev/h") != std::string::npos;
      EXPECT_EQ(continuity, level != "none") << method << " " << level << ":\n" << r.out;
      EXPECT_EQ(shape, level == "full") << method << " " << level << ":\n" << r.out;
      if (level != "full") {
        EXPECT_NE(r.out.find("--check " + level + "): meshspline check RESULT --mesh INPUT"),
                  std::string::npos)
            << r.out;
      }
      if (bytes.empty()) bytes = slurp(out);
      EXPECT_TRUE(slurp(out) == bytes) << method << " " << level;
    }
  }
}

TEST(BuildCheckLevels, UnknownLevelAndOtherMethodsAreRefused) {
  const auto dir = cli_scratch_dir();
  CliResult r =
      run_cli("build '" + kTorus + "' --check some -o '" + (dir / "x.msp").string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--check must be full, continuity or none, not 'some'"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.msp"));
  r = run_cli("build '" + std::string(MESHSPLINE_TEST_DATA) +
              "/corpus/scattered/franke100.xy' --check none -o '" + (dir / "x.msp").string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--check is an option of --method g2 and g1 and biquartic and bicubic and "
                       "idw only, not of ct"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace meshspline::test
