// Continuity of the exact IDW surface (seed 001 Sec. 4.1), measured by sampling the exact
// patches, not their B-spline fits: every shared edge at 33 points from both sides (G0 gap / D,
// angle of the unit normals), every vertex (spread of the corner points and corner normals of
// the patches meeting there), the normal's limit when a vertex is approached from inside a
// patch along rays, and interpolation of the mesh vertices and prescribed normals. Corpus quad
// meshes and open meshes with exact normals (hemisphere, quarter cylinder, saddle).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "biquartic/idw_build.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::biquartic {
namespace {

constexpr double kPi = std::numbers::pi;

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Parameter point at t along side k, counter-clockwise (PatchSide).
Eigen::Vector2d side_point(PatchSide side, double t) {
  switch (side) {
    case PatchSide::kSouth:
      return {t, 0};
    case PatchSide::kEast:
      return {1, t};
    case PatchSide::kNorth:
      return {1 - t, 1};
    case PatchSide::kWest:
      return {0, 1 - t};
  }
  return {0, 0};
}

struct Measured {
  double interpolation = 0, normal = 0;  // corner point / D, corner normal (rad)
  double edge_g0 = 0, edge_g1 = 0;       // along shared edges
  double vertex_g0 = 0, vertex_g1 = 0;   // spread among the corners at a vertex
  double ray_normal_far = 0;             // angle to the vertex normal at r = 1e-3 from it
  double ray_normal_near = 0;            // ... at r = 1e-9
  double corner_jacobian = 2;            // min (S_u x S_v) . n / (|S_u| |S_v|) near corners
  double corner_angle = kPi;             // smallest angle between the side tangents at a corner
  std::size_t folds = 0;                 // patches find_idw_fold flags
  double folded_corner_angle = 0;        // largest smallest-corner-angle of a flagged patch
  // Patches whose S_u x S_v at (1/2, 1/2) is more than acos(-0.1) = 95.7 deg from the face's
  // Newell normal (a fold there by a reference independent of the check's normals; the margin
  // leaves out a sliver of catmark_lefthanded whose centre normal is 89.8 deg from the check's
  // blend and 91.1 deg from the Newell normal), and how many the check missed.
  std::size_t reversed_centres = 0, missed = 0;
};

Measured measure(const std::string& name, const PolyMesh& mesh,
                 const std::vector<Eigen::Vector3d>& normals) {
  const IdwBuild build = build_idw(mesh, normals, {1e300, 1});  // the fits are not used here
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : mesh.positions()) box.extend(p);
  const double diagonal = box.diagonal().norm();
  const auto unit = [](const IdwJet& j) { return Eigen::Vector3d(j.su.cross(j.sv).normalized()); };
  Measured m;
  std::map<std::size_t, std::vector<IdwJet>> at_vertex;
  std::vector<bool> folded(build.exact.size(), false);
  for (const BiquarticFold& fold : build.folds) folded[fold.patch.index()] = true;
  m.folds = build.folds.size();
  for (std::size_t p = 0; p < build.exact.size(); ++p) {
    const IdwPatch& patch = build.exact[p];
    double sharpest = kPi;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d c = side_point(static_cast<PatchSide>(k), 0);
      const VertexId v = build.patches.patches[p].corners[k];
      const IdwJet corner = patch.jet(c.x(), c.y());
      // Rays into the patch from the corner: u = c + r cos(a), v = c + r sin(a) inwards.
      const Eigen::Vector2d inward(c.x() == 0 ? 1 : -1, c.y() == 0 ? 1 : -1);
      sharpest = std::min(sharpest, angle(inward.x() * corner.su, inward.y() * corner.sv));
      at_vertex[v.index()].push_back(corner);
      const Eigen::Vector3d& n = normals[v.index()];
      m.interpolation =
          std::max(m.interpolation, (corner.point - mesh.position(v)).norm() / diagonal);
      m.normal = std::max(m.normal, angle(unit(corner), n));
      for (int i = 1; i < 32; ++i) {
        const double a = kPi / 2 * i / 32;
        const auto at = [&](double r) {
          return patch.jet(c.x() + inward.x() * r * std::cos(a),
                           c.y() + inward.y() * r * std::sin(a));
        };
        m.ray_normal_far = std::max(m.ray_normal_far, angle(unit(at(1e-3)), n));
        const IdwJet near = at(1e-9);
        m.ray_normal_near = std::max(m.ray_normal_near, angle(unit(near), n));
        m.corner_jacobian = std::min(
            m.corner_jacobian, near.su.cross(near.sv).dot(n) / (near.su.norm() * near.sv.norm()));
      }
    }
    m.corner_angle = std::min(m.corner_angle, sharpest);
    if (folded[p]) m.folded_corner_angle = std::max(m.folded_corner_angle, sharpest);
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k)
      newell += mesh.position(build.patches.patches[p].corners[k])
                    .cross(mesh.position(build.patches.patches[p].corners[(k + 1) % 4]));
    const IdwJet centre = patch.jet(0.5, 0.5);
    const Eigen::Vector3d normal = centre.su.cross(centre.sv);
    if (normal.dot(newell) < -0.1 * normal.norm() * newell.norm()) {
      ++m.reversed_centres;
      m.missed += !folded[p];
    }
  }
  for (const auto& [v, corners] : at_vertex)
    for (const IdwJet& a : corners)
      for (const IdwJet& b : corners) {
        m.vertex_g0 = std::max(m.vertex_g0, (a.point - b.point).norm() / diagonal);
        m.vertex_g1 = std::max(m.vertex_g1, angle(unit(a), unit(b)));
      }
  for (const PatchAdjacency& e : build.patches.adjacency)
    for (int i = 0; i <= 32; ++i) {
      const double t = i / 32.0;
      const Eigen::Vector2d x = side_point(e.a.side, t), y = side_point(e.b.side, 1 - t);
      const IdwJet a = build.exact[e.a.patch.index()].jet(x.x(), x.y());
      const IdwJet b = build.exact[e.b.patch.index()].jet(y.x(), y.y());
      m.edge_g0 = std::max(m.edge_g0, (a.point - b.point).norm() / diagonal);
      m.edge_g1 = std::max(m.edge_g1, angle(unit(a), unit(b)));
    }
  std::cout << name << ": " << build.exact.size() << " exact IDW patches; interpolation "
            << m.interpolation << " D, normal " << m.normal << " rad; edges G0 " << m.edge_g0
            << " D, G1 " << m.edge_g1 << " rad; vertices G0 " << m.vertex_g0
            << " D, corner normals " << m.vertex_g1
            << " rad; normal vs vertex normal at r = 1e-3: " << m.ray_normal_far
            << " rad, at r = 1e-9: " << m.ray_normal_near << " rad; min corner Jacobian "
            << m.corner_jacobian << ", smallest corner angle " << m.corner_angle * 180 / kPi
            << " deg; folded patches " << m.folds << " (largest smallest corner angle among them "
            << m.folded_corner_angle * 180 / kPi << " deg), " << m.reversed_centres
            << " with the centre's normal over 95.7 deg from the face's (" << m.missed
            << " not flagged)\n";
  return m;
}

// The acceptance figures of issue 6 for the exact surface. G1 at the vertices: the patches'
// corner normals agree and the normal tends to the vertex normal along every ray into a patch.
void expect_g1(const Measured& m) {
  EXPECT_LE(m.interpolation, 1e-12);
  EXPECT_LE(m.normal, 1e-10);
  EXPECT_LE(m.edge_g0, 1e-12);
  EXPECT_LE(m.edge_g1, 1e-8);
  EXPECT_LE(m.vertex_g0, 1e-12);
  EXPECT_LE(m.vertex_g1, 1e-10);
  EXPECT_LE(m.ray_normal_near, 1e-6);
  EXPECT_GT(m.corner_jacobian, 0);
  EXPECT_EQ(m.folds, 0u);
  EXPECT_EQ(m.reversed_centres, 0u);
}

// A corpus mesh with its normals (the file's, estimated where it gives none).
Measured measure_corpus(const std::string& name) {
  const PolyMesh mesh(
      read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name));
  return measure(name, mesh, vertex_normals(mesh).normals);
}

class IdwOnQuadMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(IdwOnQuadMesh, IsG1AlongEdgesAndAtVertices) {
  expect_g1(measure_corpus(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Corpus, IdwOnQuadMesh,
                         ::testing::Values("generated/cube.obj", "generated/cubesphere_1.obj",
                                           "generated/cubesphere_2.obj",
                                           "generated/cubesphere_4.obj",
                                           "generated/cubesphere_8.obj", "generated/torus_6x4.obj",
                                           "generated/torus_10x8.obj", "generated/torus_20x16.obj",
                                           "real/catmark_cube.obj", "real/catmark_torus.obj"));

// FAILS (measured 04:30 UTC): these meshes have patch corners sharper than the IDW blend
// stands (smallest angle between the side tangents 31.5 and 26.4 deg; in a planar model with
// equal tangent lengths the blend of the two corner edge functions folds below about 37 deg).
// Near such corners S_u x S_v turns against the vertex normal (min corner Jacobian -0.91,
// -0.995), so the normal flips along some rays into the patch. Edges stay G1 (<= 3e-15 rad),
// the corner normals agree (<= 3e-15 rad), interpolation is exact. The fold check flags them
// (IdwFoldCheck below), and `build --method idw` can warn with describe_folds(IdwBuild).
INSTANTIATE_TEST_SUITE_P(DISABLED_CorpusFoldsAtSharpCorners, IdwOnQuadMesh,
                         ::testing::Values("real/catmark_toroidal_tet.obj",
                                           "real/catmark_lefthanded.obj"));

// The fold check (idw_fold.hpp) sees those folds. On catmark_toroidal_tet only at sharp
// corners: the corner Jacobian measured above along rays from the vertices (with the vertex
// normal, not the check's blend) is negative, and every flagged patch has a corner sharper
// than 45 deg. On catmark_lefthanded also inside patches with right-angled corners (measured:
// 194 of 434 patches flagged, 143 of them at grid points; sliver quads 0.003 by 0.03, whose
// edge functions reach far past the opposite side): every patch whose centre's normal is more
// than 95.7 deg from the face's Newell normal (156) is among them.
TEST(IdwFoldCheck, FlagsThePatchesWithSharpCornersOfCatmarkToroidalTet) {
  const Measured m = measure_corpus("real/catmark_toroidal_tet.obj");
  EXPECT_LT(m.corner_jacobian, 0);
  EXPECT_GT(m.folds, 0u);
  EXPECT_LT(m.folded_corner_angle, kPi / 4);
}

TEST(IdwFoldCheck, FlagsEveryReversedPatchOfCatmarkLefthanded) {
  const Measured m = measure_corpus("real/catmark_lefthanded.obj");
  EXPECT_LT(m.corner_jacobian, 0);
  EXPECT_GT(m.reversed_centres, 0u);
  EXPECT_EQ(m.missed, 0u);
}

// A planar rhombus of corner angle alpha (normals all +z): docs/idw.md's planar model, where
// the blend folds below about 37 deg with equal tangent lengths.
TEST(IdwFoldCheck, PlanarRhombusFoldsOnlyBelowAbout37Degrees) {
  for (const double degrees : {20.0, 30.0, 34.0, 40.0, 45.0, 60.0, 90.0}) {
    const double a = degrees * kPi / 180;
    PolygonSoup soup;
    soup.positions = {
        {0, 0, 0}, {1, 0, 0}, {1 + std::cos(a), std::sin(a), 0}, {std::cos(a), std::sin(a), 0}};
    soup.faces = {{VertexId(0), VertexId(1), VertexId(2), VertexId(3)}};
    const PolyMesh mesh(soup);
    const std::vector<Eigen::Vector3d> normals(4, Eigen::Vector3d::UnitZ());
    const IdwBuild build = build_idw(mesh, normals, {1e300, 1});
    std::cout << "rhombus " << degrees << " deg: " << build.folds.size() << " folded patch";
    if (!build.folds.empty())
      std::cout << " at (u, v) = (" << build.folds[0].u << ", " << build.folds[0].v << "), cosine "
                << build.folds[0].cosine;
    std::cout << '\n';
    EXPECT_EQ(build.folds.empty(), degrees > 37) << degrees << " deg";
    const std::string warning = describe_folds(build);
    EXPECT_EQ(warning.empty(), build.folds.empty());
    if (!build.folds.empty()) {
      EXPECT_NE(warning.find("1 of 1 patches fold"), std::string::npos) << warning;
      EXPECT_NE(warning.find("37 degrees"), std::string::npos) << warning;
    }
  }
}

// An m x n quad grid of the parametric surface f on [0, 1]^2, normals from g.
template <class F, class G>
std::pair<PolyMesh, std::vector<Eigen::Vector3d>> sampled_grid(int m, int n, F f, G g) {
  PolygonSoup soup;
  std::vector<Eigen::Vector3d> normals;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) {
      soup.positions.push_back(f(double(i) / m, double(j) / n));
      normals.push_back(g(double(i) / m, double(j) / n).normalized());
    }
  const auto corner = [n](int i, int j) { return VertexId(i * (n + 1) + j); };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      soup.faces.push_back(
          {corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)});
  PolyMesh mesh(soup);
  std::vector<Eigen::Vector3d> by_vertex(mesh.num_vertices());
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    by_vertex[v] = normals[mesh.source_vertex(VertexId(v)).index()];
  return {std::move(mesh), by_vertex};
}

TEST(IdwOnOpenMesh, QuarterCylinderIsG1) {
  const auto [mesh, normals] = sampled_grid(
      6, 3,
      [](double s, double t) {
        return Eigen::Vector3d(std::cos(kPi / 2 * s), std::sin(kPi / 2 * s), t);
      },
      [](double s, double) {
        return Eigen::Vector3d(std::cos(kPi / 2 * s), std::sin(kPi / 2 * s), 0);
      });
  expect_g1(measure("quarter cylinder 6 x 3", mesh, normals));
}

TEST(IdwOnOpenMesh, SaddleIsG1) {
  const auto [mesh, normals] = sampled_grid(
      5, 5,
      [](double s, double t) {
        return Eigen::Vector3d(2 * s - 1, 2 * t - 1,
                               (2 * s - 1) * (2 * s - 1) - (2 * t - 1) * (2 * t - 1));
      },
      [](double s, double t) { return Eigen::Vector3d(-2 * (2 * s - 1), 2 * (2 * t - 1), 1); });
  expect_g1(measure("saddle 5 x 5", mesh, normals));
}

// The faces of a corpus cube-sphere (unit sphere, centre 0) whose corners all satisfy `keep`,
// with radial normals.
template <class Keep>
std::pair<PolyMesh, std::vector<Eigen::Vector3d>> sphere_part(const char* name, Keep keep) {
  const PolygonSoup sphere =
      read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus/generated" / name);
  PolygonSoup part;
  std::map<std::size_t, VertexId> kept;
  for (const auto& face : sphere.faces) {
    if (!std::all_of(face.begin(), face.end(),
                     [&](VertexId v) { return keep(sphere.positions[v.index()]); }))
      continue;
    std::vector<VertexId> corners;
    for (const VertexId v : face) {
      auto [it, added] = kept.try_emplace(v.index(), VertexId(part.positions.size()));
      if (added) part.positions.push_back(sphere.positions[v.index()]);
      corners.push_back(it->second);
    }
    part.faces.push_back(corners);
  }
  PolyMesh mesh(part);
  std::vector<Eigen::Vector3d> normals;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    normals.push_back(mesh.position(VertexId(v)).normalized());
  return {std::move(mesh), normals};
}

// max | |S| - 1 | over a 33 x 33 grid of every exact patch.
double sphere_deviation(const PolyMesh& mesh, const std::vector<Eigen::Vector3d>& normals) {
  const IdwBuild build = build_idw(mesh, normals, {1e300, 1});
  double deviation = 0;
  for (const IdwPatch& patch : build.exact)
    for (int i = 0; i <= 32; ++i)
      for (int j = 0; j <= 32; ++j)
        deviation = std::max(deviation, std::abs(patch.position(i / 32.0, j / 32.0).norm() - 1));
  return deviation;
}

TEST(IdwOnOpenMesh, HemisphereIsG1) {
  const auto [mesh, normals] =
      sphere_part("cubesphere_4.obj", [](const Eigen::Vector3d& p) { return p.z() > -1e-12; });
  ASSERT_FALSE(mesh.is_closed());
  expect_g1(measure("hemisphere (cubesphere_4, z >= 0)", mesh, normals));
}

// The paper's example (Fig. 21, 26): a hexahedron with three faces on a sphere, here the
// octant x, y, z >= 0 of the cube-sphere: 3 quads (cubesphere_2), then 12 and 48. The IDW
// surface measured against the sphere. Its edge functions are linear in the distance to the
// edge (the tangent plane, no curvature across it), so the deviation falls as h^2 once the
// quads are small: more than 2^1.5 per halving of h between the two finer levels.
TEST(IdwOnOpenMesh, ThreeFacesOnTheSphereApproachIt) {
  const auto octant = [](const Eigen::Vector3d& p) { return p.minCoeff() > -1e-12; };
  const auto [coarse_mesh, coarse_normals] = sphere_part("cubesphere_2.obj", octant);
  ASSERT_EQ(coarse_mesh.num_faces(), 3u);
  expect_g1(measure("sphere octant, 3 quads (cubesphere_2)", coarse_mesh, coarse_normals));
  std::vector<double> deviation;
  for (const char* name : {"cubesphere_2.obj", "cubesphere_4.obj", "cubesphere_8.obj"}) {
    const auto [mesh, normals] = sphere_part(name, octant);
    deviation.push_back(sphere_deviation(mesh, normals));
    std::cout << "sphere octant, " << mesh.num_faces() << " quads: max | |S| - 1 | "
              << deviation.back() << '\n';
  }
  EXPECT_LT(deviation[1], deviation[0]);
  EXPECT_GT(deviation[1] / deviation[2], std::pow(2.0, 1.5));
}

}  // namespace
}  // namespace meshspline::biquartic
