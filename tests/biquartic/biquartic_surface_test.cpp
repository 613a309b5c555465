// The public facade (meshspline/biquartic.hpp) hands on the folds the build finds.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "biquartic/biquartic_build.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

TEST(BiquarticSurface, ReportsTheFoldsOfTheBuild) {
  const PolyMesh mesh(read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" /
                                        "real/catmark_lefthanded.obj"));
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh).normals;
  const BiquarticSurface surface = build_biquartic_surface(mesh, normals);
  const biquartic::BiquarticBuild build =
      biquartic::build_on_polygons(mesh, normals, biquartic::PatchKind::kBiquartic);
  ASSERT_FALSE(build.folds.empty());
  ASSERT_EQ(surface.folds.size(), build.folds.size());
  for (std::size_t k = 0; k < build.folds.size(); ++k) {
    EXPECT_EQ(surface.folds[k].patch, build.folds[k].patch);
    EXPECT_LE(surface.folds[k].cosine, 0);
  }
  EXPECT_EQ(surface.overturned_edges, static_cast<int>(build.net.overturned.size()));
  const std::string text = describe_folds(surface);
  EXPECT_EQ(text, biquartic::describe_folds(build));
  EXPECT_NE(text.find(std::to_string(build.folds.size()) + " of 434 patches fold"),
            std::string::npos)
      << text;

  const BiquarticSurface cube = build_biquartic_surface(PolyMesh(read_polygon_soup(
      std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / "generated/cube.obj")));
  EXPECT_TRUE(cube.folds.empty());
  EXPECT_EQ(describe_folds(cube), "");
}

}  // namespace
}  // namespace meshspline
