// The biquartic, bicubic and IDW builds run their per-edge, per-vertex and per-patch loops on
// oneTBB: built on 1 and on 2 threads, every control point, knot, curve-net coefficient,
// residual and fold must be the same bits, and an error must name the lowest failing edge.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "biquartic/bicubic_build.hpp"
#include "biquartic/bicubic_curve.hpp"
#include "biquartic/biquartic_build.hpp"
#include "biquartic/idw_build.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::biquartic {
namespace {

struct Corpus {
  PolyMesh mesh;
  std::vector<Eigen::Vector3d> normals;  // the file's, estimated where it gives none
};

Corpus corpus(const std::string& name) {
  PolyMesh mesh(read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name));
  std::vector<Eigen::Vector3d> normals = vertex_normals(mesh).normals;
  return {std::move(mesh), std::move(normals)};
}

template <class Result>
Result on_threads(std::size_t threads, const std::function<Result()>& build) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  return build();
}

// The numbers, as their bits (so -0 and 0 differ, and NaN equals itself).
std::vector<std::uint64_t> bits(std::initializer_list<double> values) {
  std::vector<std::uint64_t> result;
  for (const double x : values) result.push_back(std::bit_cast<std::uint64_t>(x));
  return result;
}

void append(std::vector<std::uint64_t>& out, const Eigen::Vector3d& p) {
  for (const std::uint64_t b : bits({p.x(), p.y(), p.z()})) out.push_back(b);
}

std::vector<std::uint64_t> patch_bits(const PatchSet& set) {
  std::vector<std::uint64_t> out;
  for (const Patch& patch : set.patches) {
    for (const double k : patch.surface.knots_u()) out.push_back(std::bit_cast<std::uint64_t>(k));
    for (const double k : patch.surface.knots_v()) out.push_back(std::bit_cast<std::uint64_t>(k));
    for (const Eigen::Vector3d& p : patch.surface.control_points()) append(out, p);
  }
  return out;
}

std::vector<std::uint64_t> fold_bits(const std::vector<BiquarticFold>& folds) {
  std::vector<std::uint64_t> out;
  for (const BiquarticFold& fold : folds) {
    out.push_back(static_cast<std::uint64_t>(fold.patch.index()));
    for (const std::uint64_t b : bits({fold.u, fold.v, fold.cosine})) out.push_back(b);
  }
  return out;
}

std::vector<std::uint64_t> net_bits(const CurveNet& net) {
  std::vector<std::uint64_t> out;
  for (const EdgeNet& e : net.edges)
    for (const Eigen::Vector3d& p : {e.curve.p0, e.curve.t0, e.curve.p1, e.curve.t1, e.normal.n0,
                                     e.normal.n1, e.normal.a2, e.normal.a3})
      append(out, p);
  for (const double r : net.vertex_residual) out.push_back(std::bit_cast<std::uint64_t>(r));
  for (const EdgeId e : net.overturned) out.push_back(static_cast<std::uint64_t>(e.index()));
  for (const std::uint64_t b : bits({net.max_orthogonality_residual})) out.push_back(b);
  out.push_back(static_cast<std::uint64_t>(net.vertex_condition_steps));
  out.push_back(static_cast<std::uint64_t>(net.curvature_conditions));
  out.push_back(static_cast<std::uint64_t>(net.collinear_vertices));
  return out;
}

void expect_same_build(const BiquarticBuild& one, const BiquarticBuild& two) {
  ASSERT_EQ(one.patches.patches.size(), two.patches.patches.size());
  EXPECT_TRUE(patch_bits(one.patches) == patch_bits(two.patches));
  EXPECT_TRUE(fold_bits(one.folds) == fold_bits(two.folds));
  EXPECT_TRUE(net_bits(one.net) == net_bits(two.net));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(one.max_g1_residual),
            std::bit_cast<std::uint64_t>(two.max_g1_residual));
  EXPECT_EQ(one.min_rank, two.min_rank);
}

// Built on 1 and on 2 threads, expected the same; the 1-thread build.
BiquarticBuild same_on_one_and_two_threads(const std::function<BiquarticBuild()>& build) {
  const BiquarticBuild one = on_threads<BiquarticBuild>(1, build);
  expect_same_build(one, on_threads<BiquarticBuild>(2, build));
  return one;
}

TEST(BiquarticThreads, CatmarkLefthandedIsTheSameOnOneAndTwoThreads) {
  // 434 quads: the collinear restart, all four candidate nets fold (the chord-length ones
  // least: 13 folded patches), 3 overturned edge normals.
  const Corpus c = corpus("real/catmark_lefthanded.obj");
  const BiquarticBuild one =
      same_on_one_and_two_threads([&] { return build_biquartic(c.mesh, c.normals); });
  EXPECT_EQ(one.folds.size(), 13u);
  EXPECT_EQ(one.net.tangent_length, TangentLength::kChord);
  EXPECT_EQ(one.net.overturned.size(), 3u);
}

TEST(BiquarticThreads, QuadrangulatedTorusIsTheSameOnOneAndTwoThreads) {
  // Triangles quadrangulated (valence-3 centres: the curvature conditions).
  const Corpus c = corpus("generated/torus_10x8_tri.obj");
  const BiquarticBuild one = same_on_one_and_two_threads(
      [&] { return build_on_polygons(c.mesh, c.normals, PatchKind::kBiquartic); });
  EXPECT_TRUE(one.net.curvature_conditions);
}

TEST(BicubicThreads, CubeWithHolesIsTheSameOnOneAndTwoThreads) {
  // Open, 320 quads, 44 of them fold.
  const Corpus c = corpus("real/cube_fholes.obj");
  const BiquarticBuild one =
      same_on_one_and_two_threads([&] { return build_bicubic(c.mesh, c.normals); });
  EXPECT_EQ(one.folds.size(), 44u);
}

TEST(BicubicThreads, NamesTheLowestFailingEdgeOnAnyThreadCount) {
  // catmark_lefthanded has edges whose end normals are parallel but not orthogonal to them;
  // the lowest, found edge by edge here, is the one the build must name.
  const Corpus c = corpus("real/catmark_lefthanded.obj");
  std::vector<std::size_t> failing;
  for (std::size_t e = 0; e < c.mesh.num_edges(); ++e) {
    const HalfedgeId h = c.mesh.halfedge(EdgeId(e));
    const VertexId a = c.mesh.tail(h), b = c.mesh.head(h);
    const BicubicCurveFit fit = bicubic_edge_curve(c.mesh.position(a), c.normals[a.index()],
                                                   c.mesh.position(b), c.normals[b.index()]);
    if (!(fit.residual <= 1e-9)) failing.push_back(e);
  }
  ASSERT_GE(failing.size(), 2u);  // otherwise the order of the loop could not matter
  const std::string expected = "edge " + std::to_string(failing.front()) + " (vertices";
  for (const std::size_t threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    try {
      build_bicubic(c.mesh, c.normals);
      ADD_FAILURE() << "no error on " << threads << " threads";
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()).rfind(expected, 0), 0u) << error.what();
    }
  }
}

TEST(IdwThreads, CatmarkToroidalTetIsTheSameOnOneAndTwoThreads) {
  // 12 of 24 exact patches fold, at their corners of 31.5 degrees (docs/biquartic.md).
  const Corpus c = corpus("real/catmark_toroidal_tet.obj");
  const IdwFitOptions options{1e-4, 16};
  const auto build = [&] { return build_idw(c.mesh, c.normals, options); };
  const IdwBuild one = on_threads<IdwBuild>(1, build);
  const IdwBuild two = on_threads<IdwBuild>(2, build);
  EXPECT_EQ(one.folds.size(), 12u);
  EXPECT_TRUE(patch_bits(one.patches) == patch_bits(two.patches));
  EXPECT_TRUE(fold_bits(one.folds) == fold_bits(two.folds));
  ASSERT_EQ(one.fits.size(), two.fits.size());
  for (std::size_t f = 0; f < one.fits.size(); ++f) {
    EXPECT_EQ(one.fits[f].spans, two.fits[f].spans);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(one.fits[f].error),
              std::bit_cast<std::uint64_t>(two.fits[f].error));
  }
}

}  // namespace
}  // namespace meshspline::biquartic
