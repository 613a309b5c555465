#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/run_cli.hpp"
#include "io/native_format.hpp"
#include "io/patch_fixtures.hpp"
#include "io/read_result.hpp"

namespace meshspline {
namespace {

namespace fs = std::filesystem;

fs::path write_cube(const fs::path& dir) {
  const fs::path path = dir / "cube.msp";
  std::ofstream out(path);
  io::write_native(out, io::testing::pillowed_cube(3, 0.4), "cube.obj");
  return path;
}

TEST(ExportCommand, WritesEveryFormatPickedByExtension) {
  const fs::path dir = test::cli_scratch_dir();
  const fs::path cube = write_cube(dir);
  for (const char* name :
       {"c.step", "c.stp", "c.igs", "c.iges", "c.obj", "c.ply", "c.msp", "c.mspb"}) {
    fs::remove(dir / name);
    const test::CliResult r =
        test::run_cli("export '" + cube.string() + "' -o '" + (dir / name).string() + "'");
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
  }
  // STEP and IGES read back as the six patches.
  EXPECT_EQ(io::read_result(dir / "c.step").patches.size(), 6u);
  EXPECT_EQ(io::read_result(dir / "c.iges").patches.size(), 6u);
  // .msp to .msp keeps the patches exactly; the source becomes the file converted.
  EXPECT_EQ(io::read_result(dir / "c.msp").patches[3].surface.control_points(),
            io::read_result(cube).patches[3].surface.control_points());
  // .mspb back to .msp gives the bytes of converting the .msp directly, but for the source.
  const test::CliResult back = test::run_cli("export '" + (dir / "c.mspb").string() + "' -o '" +
                                             (dir / "back.msp").string() + "'");
  ASSERT_EQ(back.status, 0) << back.err;
  std::string direct = test::slurp(dir / "c.msp"), via_binary = test::slurp(dir / "back.msp");
  const auto drop_source = [](std::string& text, const std::string& source) {
    const std::size_t at = text.find("\"source\":\"" + source + "\"");
    ASSERT_NE(at, std::string::npos) << source;
    text.erase(at, source.size() + 11);
  };
  drop_source(direct, cube.string());
  drop_source(via_binary, (dir / "c.mspb").string());
  EXPECT_EQ(direct, via_binary);
}

TEST(ExportCommand, AsciiPlyAndSampling) {
  const fs::path dir = test::cli_scratch_dir();
  const fs::path cube = write_cube(dir);
  const test::CliResult r = test::run_cli("export '" + cube.string() + "' -o '" +
                                          (dir / "a.ply").string() + "' --ascii --samples 4");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = test::slurp(dir / "a.ply");
  EXPECT_NE(text.find("format ascii 1.0"), std::string::npos);
  // 6 x 16 samples, corners shared by 3 faces, 2 inner samples per cube edge shared by 2.
  EXPECT_NE(text.find("element vertex 56\n"), std::string::npos);
  EXPECT_NE(text.find("element face 108\n"), std::string::npos);
}

TEST(ExportCommand, ErrorsAreOneLineAndLeaveNoFile) {
  const fs::path dir = test::cli_scratch_dir();
  const fs::path cube = write_cube(dir);
  test::CliResult r =
      test::run_cli("export '" + cube.string() + "' -o '" + (dir / "x.stl").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("meshspline: error: cannot write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(supported: .msp, .mspb, .step, .stp, .igs, .iges, .obj, .ply)"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "x.stl"));

  r = test::run_cli("export '" + cube.string() + "' -o '" + (dir / "missing" / "x.step").string() +
                    "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/missing' does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "missing"));

  r = test::run_cli("export '" + (dir / "nothing.msp").string() + "' -o '" +
                    (dir / "x.step").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot open"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.step"));

  r = test::run_cli("export '" + cube.string() + "' -o '" + (dir / "x.obj").string() +
                    "' --samples 4 --chord-tol 0.1");
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(fs::exists(dir / "x.obj"));

  r = test::run_cli("export '" + cube.string() + "' -o '" + (dir / "x.obj").string() +
                    "' --samples 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("samples must lie in 2.."), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.obj"));
}

}  // namespace
}  // namespace meshspline
