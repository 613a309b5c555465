// Shape of the seed 000 Coons surfaces against the surfaces the corpus meshes were sampled
// from: the torus with classic (Eq. 10) and revolution (Sec. 4, Fig. 8-9) tangents, and the
// sphere under cube-sphere refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "meshspline/distance.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

DistanceReport deviation(const std::string& name, CoonsTangents tangents, CoonsTangentLength length,
                         const AnalyticSurface& surface) {
  return measure_distance(
      test::build_corpus_coons(name, {CoonsContinuity::kG2, tangents, length}).patches, surface);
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
  const Torus torus{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2.0, 1.0};
  for (const char* name : {"generated/torus_6x4.obj", "generated/torus_10x8.obj"}) {
    const DistanceReport classic =
        deviation(name, CoonsTangents::kClassic, CoonsTangentLength::kChord, torus);
    const DistanceReport revolution =
        deviation(name, CoonsTangents::kRevolution, CoonsTangentLength::kChord, torus);
    const DistanceReport classic_eq10 =
        deviation(name, CoonsTangents::kClassic, CoonsTangentLength::kProjection, torus);
    const DistanceReport revolution_eq10 =
        deviation(name, CoonsTangents::kRevolution, CoonsTangentLength::kProjection, torus);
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

// torus_10x8_tri (each quad of torus_10x8 split along a diagonal): paired, its triangles make
// the quads of torus_10x8 again and the surface is that one's (max distance / r 0.0123); split
// into three quads each (Sec. 5.1) it strays further at the worst point (0.0227), as close in
// the mean (rms 0.0055 both).
TEST(CoonsShape, PairedTrianglesFollowTheTorusAsItsQuadsDo) {
  const Torus torus{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2.0, 1.0};
  const auto distance = [&](const char* name, Triangles triangles) {
    CoonsOptions options;
    options.triangles = triangles;
    const CoonsSurface built = test::build_corpus_coons(name, options);
    return std::pair(built.quads, measure_distance(built.patches, torus));
  };
  const auto [quads, from_quads] = distance("generated/torus_10x8.obj", Triangles::kPaired);
  const auto [paired_quads, paired] = distance("generated/torus_10x8_tri.obj", Triangles::kPaired);
  const auto [split_quads, split] = distance("generated/torus_10x8_tri.obj", Triangles::kSplit);
  std::cout << "torus_10x8_tri: distance to the torus / r, max / rms: paired " << paired.max_rel
            << " / " << paired.rms_rel << " (" << paired_quads << " quads), split " << split.max_rel
            << " / " << split.rms_rel << " (" << split_quads << "); torus_10x8 "
            << from_quads.max_rel << " / " << from_quads.rms_rel << '\n';
  EXPECT_EQ(paired_quads, quads);
  EXPECT_EQ(split_quads, 6 * quads);
  EXPECT_NEAR(paired.max_rel, from_quads.max_rel, 1e-9);
  EXPECT_LT(paired.max_rel, split.max_rel);
}

TEST(CoonsShape, CubeSphereDeviationDecreasesUnderRefinement) {
  const Sphere sphere{Eigen::Vector3d::Zero(), 1.0};
  for (const CoonsTangentLength length :
       {CoonsTangentLength::kProjection, CoonsTangentLength::kChord}) {
    std::vector<double> errors;
    for (const int n : {1, 2, 4, 8}) {
      const std::string name = "generated/cubesphere_" + std::to_string(n) + ".obj";
      const DistanceReport d = deviation(name, CoonsTangents::kRevolution, length, sphere);
      errors.push_back(d.max_rel);
      std::cout << name
                << (length == CoonsTangentLength::kChord ? " (chord lengths)" : " (Eq. 10 lengths)")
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
