#include "io/read_result.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/cad_exchange.hpp"
#include "io/native_format.hpp"
#include "io/patch_fixtures.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

std::filesystem::path temporary_folder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("meshspline-io-" + name + "-" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

TEST(ReadResult, ReadsTheNativeFormat) {
  const std::filesystem::path folder = temporary_folder("read-native");
  const PatchSet cube = testing::pillowed_cube(3, 0.4);
  {
    std::ofstream out(folder / "cube.msp");
    write_native(out, cube, "cube.obj");
  }
  const PatchSet back = read_result(folder / "cube.msp");
  EXPECT_EQ(back.method, cube.method);
  ASSERT_EQ(back.patches.size(), 6u);
  EXPECT_EQ(back.adjacency.size(), 12u);
  EXPECT_EQ(back.patches[4].surface.control_points(), cube.patches[4].surface.control_points());
  std::filesystem::remove_all(folder);
}

TEST(ReadResult, ReadsStepAndIgesFaces) {
  const std::filesystem::path folder = temporary_folder("read-cad");
  const PatchSet cube = testing::pillowed_cube(3, 0.4);
  write_step(cube, folder / "cube.stp", {});
  write_iges(cube, folder / "cube.igs", {});
  for (const char* name : {"cube.stp", "cube.igs"}) {
    const PatchSet back = read_result(folder / name);
    ASSERT_EQ(back.patches.size(), 6u) << name;
    EXPECT_TRUE(back.adjacency.empty()) << name;
    for (std::size_t i = 0; i < 6; ++i)
      EXPECT_LE(
          (back.patches[i].surface.evaluate(0.3, 0.8) - cube.patches[i].surface.evaluate(0.3, 0.8))
              .norm(),
          1e-12)
          << name << " patch " << i;
  }
  std::filesystem::remove_all(folder);
}

TEST(ReadResult, RejectsUnknownExtensionsAndMissingFiles) {
  EXPECT_THROW(read_result("result.json"), InputError);
  EXPECT_THROW(read_result("/nonexistent/folder/result.msp"), InputError);
  EXPECT_THROW(read_result("/nonexistent/folder/result.step"), InputError);
}

}  // namespace
}  // namespace meshspline::io
