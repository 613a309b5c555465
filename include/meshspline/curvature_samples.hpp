#pragma once
// The one way curvature is sampled for the shape measures, on the patches of any method and on
// the Catmull-Clark limit surface the fairness is compared against (docs/measuring-smoothness.md,
// "Shape"): kh = max(|k1|, |k2|) h at the centres of an m x m grid of every patch's (or
// subdivision face's) parameter domain, h being the largest distance between two corners of the
// input face the patch stands on, so kh is the turning across one face, free of scale.
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline {

struct CurvatureSampling {
  int grid = 16;             // m: samples per patch at ((i + 1/2) / m, (j + 1/2) / m)
  int quadrature_order = 8;  // Gauss-Legendre nodes per knot span per direction, for the energy
};

struct CurvatureSamples {
  std::vector<double> kh;        // one per regular sample, patch by patch, row by row
  int singular = 0;              // samples where S_u x S_v vanishes (no curvature defined)
  double thin_plate_energy = 0;  // integral of k1^2 + k2^2 dA (dimensionless)
  double area = 0;
};

// h of a face: the largest distance between two of its corners.
double face_size(const PolyMesh& mesh, FaceId f);

// Nearest-rank percentiles: the value at sorted position ceil(p n) - 1. All zero when empty.
struct Percentiles {
  double p50 = 0;
  double p90 = 0;
  double p99 = 0;
  double max = 0;
};

Percentiles percentiles(std::vector<double> values);

}  // namespace meshspline
