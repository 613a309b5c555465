#include "meshspline/subdivision_curvature_samples.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "meshspline/differential_geometry.hpp"
#include "meshspline/error.hpp"
#include "spline/gauss_legendre.hpp"

namespace meshspline {
namespace {

// Grid samples and the thin-plate energy by the tensor Gauss-Legendre rule on [0, 1]^2 of one
// (sub-)face.
void sample_sub_face(const CatmullClarkLimit& limit, FaceId f, int sub_face, double h, int grid,
                     const spline::QuadratureRule& rule, CurvatureSamples& samples) {
  for (int j = 0; j < grid; ++j) {
    for (int i = 0; i < grid; ++i) {
      const std::optional<PrincipalCurvatures> k =
          principal_curvatures(limit.evaluate(f, sub_face, (i + 0.5) / grid, (j + 0.5) / grid));
      if (!k) {
        ++samples.singular;
        continue;
      }
      samples.kh.push_back(std::max(std::abs(k->k1), std::abs(k->k2)) * h);
    }
  }
  for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
    for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
      const SurfaceJet jet =
          limit.evaluate(f, sub_face, 0.5 * (1 + rule.nodes[a]), 0.5 * (1 + rule.nodes[b]));
      const std::optional<PrincipalCurvatures> k = principal_curvatures(jet);
      if (!k) continue;
      const double area = 0.25 * rule.weights[a] * rule.weights[b] * jet.su.cross(jet.sv).norm();
      samples.area += area;
      samples.thin_plate_energy += area * (k->k1 * k->k1 + k->k2 * k->k2);
    }
  }
}

}  // namespace

CurvatureSamples subdivision_curvature_samples(const PolyMesh& mesh, const CatmullClarkLimit& limit,
                                               const CurvatureSampling& sampling) {
  if (sampling.grid < 1) {
    throw InputError("curvature sampling: the grid must have at least 1 sample per side, not " +
                     std::to_string(sampling.grid));
  }
  const spline::QuadratureRule rule = spline::gauss_legendre(sampling.quadrature_order);
  std::vector<CurvatureSamples> faces(mesh.num_faces());
  tbb::parallel_for(std::size_t{0}, mesh.num_faces(), [&](std::size_t f) {
    const double h = face_size(mesh, FaceId(f));
    for (int sub = 0; sub < limit.num_sub_faces(FaceId(f)); ++sub) {
      sample_sub_face(limit, FaceId(f), sub, h, sampling.grid, rule, faces[f]);
    }
  });
  CurvatureSamples samples;
  for (const CurvatureSamples& face : faces) {
    samples.kh.insert(samples.kh.end(), face.kh.begin(), face.kh.end());
    samples.singular += face.singular;
    samples.thin_plate_energy += face.thin_plate_energy;
    samples.area += face.area;
  }
  return samples;
}

CurvatureSamples subdivision_curvature_samples(const PolyMesh& mesh,
                                               const CurvatureSampling& sampling) {
  return subdivision_curvature_samples(mesh, CatmullClarkLimit(mesh), sampling);
}

}  // namespace meshspline
