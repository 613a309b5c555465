// Input meshes as flat patches: each face's patches interpolate its corners and lie in its
// plane (for planar faces), with the face's orientation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "meshspline/differential_geometry.hpp"
#include "render/mesh_patches.hpp"

namespace meshspline::render {
namespace {

TEST(MeshPatches, TrianglesQuadsAndPentagonsBecomeFlatPatchesOfTheirFaces) {
  PolygonSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0},     {1, 1, 0}, {0, 1, 0},
                    {2, 0, 0}, {2.5, 0.5, 0}, {2, 1, 0}};
  soup.faces = {{VertexId(0), VertexId(1), VertexId(2)},
                {VertexId(0), VertexId(1), VertexId(2), VertexId(3)},
                {VertexId(1), VertexId(4), VertexId(5), VertexId(6), VertexId(2)}};
  const PatchSet set = mesh_as_patches(soup);
  ASSERT_EQ(set.patches.size(), 1u + 1u + 5u);
  EXPECT_EQ(set.patches[0].surface.evaluate(0, 0), soup.positions[0]);
  EXPECT_EQ(set.patches[0].surface.evaluate(1, 0), soup.positions[1]);
  EXPECT_EQ(set.patches[0].surface.evaluate(1, 1), soup.positions[2]);
  EXPECT_EQ(set.patches[1].surface.evaluate(0, 1), soup.positions[3]);
  for (std::size_t p = 0; p < set.patches.size(); ++p) {
    const BSplineSurface& s = set.patches[p].surface;
    for (double u : {0.1, 0.5, 0.9}) {
      for (double v : {0.1, 0.5, 0.9}) {
        const SurfaceJet jet = surface_jet(s, u, v);
        EXPECT_EQ(jet.point.z(), 0.0);
        const auto n = unit_normal(jet);
        ASSERT_TRUE(n);
        EXPECT_NEAR(n->z(), 1.0, 1e-15) << "patch " << p;  // counter-clockwise seen from +Z
      }
    }
  }
  EXPECT_EQ(set.patches[2].face, FaceId(2));
  EXPECT_EQ(set.patches[6].face, FaceId(2));
}

}  // namespace
}  // namespace meshspline::render
