#pragma once
// The fairness reference of the shape measures: the curvature samples and thin-plate energy
// (curvature_samples.hpp) of the Catmull-Clark limit surface of the input mesh, taken per face,
// or per quad sub-face of a face that is not a quad, with h still the size of the whole input
// face (docs/measuring-smoothness.md, "The subdivision reference").
#include "meshspline/catmull_clark_limit.hpp"
#include "meshspline/curvature_samples.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline {

// `limit` must be the limit surface of `mesh`. Samples face by face, sub-face by sub-face, row
// (constant t) by row. Throws InputError for a grid below 1 or a quadrature order outside 1..64.
CurvatureSamples subdivision_curvature_samples(const PolyMesh& mesh, const CatmullClarkLimit& limit,
                                               const CurvatureSampling& sampling = {});

CurvatureSamples subdivision_curvature_samples(const PolyMesh& mesh,
                                               const CurvatureSampling& sampling = {});

}  // namespace meshspline
