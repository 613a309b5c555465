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

DistanceReport deviation(const std::string& name, coons::TangentMethod tangents,
                         const AnalyticSurface& surface) {
  const PolyMesh mesh(
      read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name));
  coons::CoonsOptions options;
  options.tangents.method = tangents;
  coons::QuadrangulationOptions quadrangulation;
  quadrangulation.tangents = options.tangents;
  const coons::CoonsBuild build =
      coons::build_coons(coons::quadrangulate(mesh, quadrangulation), options);
  return measure_distance(build.patches, surface);
}

// The corpus tori: R = 2, r = 1 around the z axis (first line of the files).
// FAILING, disabled: the paper's claim (Fig. 21) does not hold as measured. Max / RMS distance
// to the torus, relative to r, g2: torus_6x4 classic 0.136 / 0.0695, revolution 0.153 / 0.0864;
// torus_10x8 classic 0.0118 / 0.00434, revolution 0.0165 / 0.00733 (the same with the Sec. 4
// normals instead of the file's). The revolution tangents do lie along the parallels where
// the classic ones point along the chord (top and bottom circles of torus_6x4), but they are
// shorter (ring radius x sin of the step angle), which flattens the spanning curves.
TEST(CoonsShape, DISABLED_RevolutionTangentsFollowTheTorusCloserThanClassicOnes) {
  const Torus torus{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2.0, 1.0};
  for (const char* name : {"generated/torus_6x4.obj", "generated/torus_10x8.obj"}) {
    const DistanceReport classic = deviation(name, coons::TangentMethod::classic, torus);
    const DistanceReport revolution = deviation(name, coons::TangentMethod::revolution, torus);
    std::cout << name << ": distance to the torus / r, classic max " << classic.max_rel << " rms "
              << classic.rms_rel << "; revolution max " << revolution.max_rel << " rms "
              << revolution.rms_rel << '\n';
    EXPECT_LT(revolution.max_rel, classic.max_rel) << name;
    EXPECT_LT(revolution.rms_rel, classic.rms_rel) << name;
  }
}

TEST(CoonsShape, CubeSphereDeviationDecreasesUnderRefinement) {
  const Sphere sphere{Eigen::Vector3d::Zero(), 1.0};
  std::vector<double> errors;
  for (const int n : {1, 2, 4, 8}) {
    const std::string name = "generated/cubesphere_" + std::to_string(n) + ".obj";
    const DistanceReport d = deviation(name, coons::TangentMethod::revolution, sphere);
    errors.push_back(d.max_rel);
    std::cout << name << ": distance to the sphere / radius, max " << d.max_rel << " rms "
              << d.rms_rel;
    if (errors.size() > 1)
      std::cout << ", observed order " << std::log2(errors[errors.size() - 2] / errors.back());
    std::cout << '\n';
  }
  for (std::size_t k = 1; k < errors.size(); ++k) EXPECT_LT(errors[k], errors[k - 1]);
}

}  // namespace
}  // namespace meshspline
