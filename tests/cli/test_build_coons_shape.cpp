// Shape of the seed 000 Coons surfaces against the surfaces the corpus meshes were sampled
// from: the torus with classic (Eq. 10) and revolution (Sec. 4, Fig. 8-9) tangents, and the
// sphere under cube-sphere refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "coons/coons_build.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/distance.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

DistanceReport deviation(const std::string& name, coons::TangentMethod method,
                         coons::TangentLength length, const AnalyticSurface& surface) {
  const PolyMesh mesh(
      read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name));
  coons::CoonsOptions options;
  options.tangents.method = method;
  options.tangents.length = length;
  coons::QuadrangulationOptions quadrangulation;
  quadrangulation.tangents = options.tangents;
  const coons::CoonsBuild build =
      coons::build_coons(coons::quadrangulate(mesh, quadrangulation), options);
  return measure_distance(build.patches, surface);
}

// The corpus tori: R = 2, r = 1 around the z axis (first line of the files). Fig. 21's claim
// holds once the tangents have chord lengths; with the Eq. 10 lengths the ordering is reversed.
// Max / RMS distance to the torus relative to r, g2 (measured 2026-12-13):
//   torus_6x4   Eq. 10 lengths: classic 0.136 / 0.0695, revolution 0.153 / 0.0864
//               chord lengths:  classic 0.0549 / 0.0213, revolution 0.0530 / 0.0182
//   torus_10x8  Eq. 10 lengths: classic 0.0118 / 0.00434, revolution 0.0165 / 0.00733
//               chord lengths:  classic 0.0136 / 0.00558, revolution 0.00685 / 0.00167
// Why (vertex_frame_test): the revolution tangents of the parallel edges are exact in direction
// (the classic ones are off by 30 degrees at the top circle of torus_6x4, 18 on torus_10x8),
// but Eq. 10 gives them the length ring radius x sin(step), 0.83 (6x4) and 0.94 (10x8) of the
// exact ring radius x step, where the classic projection of the tilted chord comes out longer
// (0.96, 0.98) by accident; with short tangents Eq. 11's curvature 2 (T . N) / |V|^2 is too
// large. Chord lengths make that curvature exact on circles.
TEST(CoonsShape, RevolutionTangentsFollowTheTorusCloserThanClassicOnes) {
  using coons::TangentLength, coons::TangentMethod;
  const Torus torus{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2.0, 1.0};
  for (const char* name : {"generated/torus_6x4.obj", "generated/torus_10x8.obj"}) {
    const DistanceReport classic =
        deviation(name, TangentMethod::classic, TangentLength::chord, torus);
    const DistanceReport revolution =
        deviation(name, TangentMethod::revolution, TangentLength::chord, torus);
    const DistanceReport classic_eq10 =
        deviation(name, TangentMethod::classic, TangentLength::projection, torus);
    const DistanceReport revolution_eq10 =
        deviation(name, TangentMethod::revolution, TangentLength::projection, torus);
    std::cout << name << ": distance to the torus / r, max / rms; chord lengths: classic "
              << classic.max_rel << " / " << classic.rms_rel << ", revolution "
              << revolution.max_rel << " / " << revolution.rms_rel << "; Eq. 10 lengths: classic "
              << classic_eq10.max_rel << " / " << classic_eq10.rms_rel << ", revolution "
              << revolution_eq10.max_rel << " / " << revolution_eq10.rms_rel << '\n';
    EXPECT_LT(revolution.max_rel, classic.max_rel) << name;
    EXPECT_LT(revolution.rms_rel, classic.rms_rel) << name;
    EXPECT_LT(revolution.max_rel, revolution_eq10.max_rel) << name;
    EXPECT_LT(revolution.rms_rel, revolution_eq10.rms_rel) << name;
  }
}

TEST(CoonsShape, CubeSphereDeviationDecreasesUnderRefinement) {
  const Sphere sphere{Eigen::Vector3d::Zero(), 1.0};
  for (const coons::TangentLength length :
       {coons::TangentLength::projection, coons::TangentLength::chord}) {
    std::vector<double> errors;
    for (const int n : {1, 2, 4, 8}) {
      const std::string name = "generated/cubesphere_" + std::to_string(n) + ".obj";
      const DistanceReport d = deviation(name, coons::TangentMethod::revolution, length, sphere);
      errors.push_back(d.max_rel);
      std::cout << name
                << (length == coons::TangentLength::chord ? " (chord lengths)"
                                                          : " (Eq. 10 lengths)")
                << ": distance to the sphere / radius, max " << d.max_rel << " rms " << d.rms_rel;
      if (errors.size() > 1)
        std::cout << ", observed order " << std::log2(errors[errors.size() - 2] / errors.back());
      std::cout << '\n';
    }
    for (std::size_t k = 1; k < errors.size(); ++k) EXPECT_LT(errors[k], errors[k - 1]);
  }
}

}  // namespace
}  // namespace meshspline
