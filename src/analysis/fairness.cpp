#include "meshspline/fairness.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "analysis/grid_jets.hpp"
#include "analysis/patch_fairness.hpp"
#include "analysis/validate_patches.hpp"
#include "meshspline/differential_geometry.hpp"
#include "spline/span_quadrature.hpp"

namespace meshspline {
namespace analysis {

double max_abs_curvature(const FundamentalForms& forms) {
  const double h = mean_curvature(forms);
  const double k = gaussian_curvature(forms);
  return std::abs(h) + std::sqrt(std::max(h * h - k, 0.0));
}

PatchFairness patch_fairness(const BSplineSurface& surface, const spline::QuadratureRule& rule) {
  PatchFairness result;
  const spline::LineQuadrature u =
      spline::span_nodes(surface.knots_u(), surface.u_start(), surface.u_end(), rule);
  const spline::LineQuadrature v =
      spline::span_nodes(surface.knots_v(), surface.v_start(), surface.v_end(), rule);
  const std::vector<SurfaceJet> jets = grid_jets(surface, u.nodes, v.nodes);
  const std::size_t n = rule.nodes.size();
  // In the order of span_quadrature.
  for (std::size_t i = 0; i < u.nodes.size(); i += n) {
    for (std::size_t j = 0; j < v.nodes.size(); j += n) {
      for (std::size_t a = i; a < i + n; ++a) {
        for (std::size_t b = j; b < j + n; ++b) {
          const SurfaceJet& jet = jets[b * u.nodes.size() + a];
          const std::optional<FundamentalForms> forms = fundamental_forms(jet);
          if (!forms) {
            ++result.singular_nodes;
            continue;
          }
          const double weight = u.weights[a] * v.weights[b];
          const double area_element = jet.su.cross(jet.sv).norm();
          const double h = mean_curvature(*forms);
          const double k = gaussian_curvature(*forms);
          // k1^2 + k2^2 = (k1 + k2)^2 - 2 k1 k2 = 4 H^2 - 2 K.
          result.area += weight * area_element;
          result.thin_plate_energy += weight * area_element * (4 * h * h - 2 * k);
          const double max_abs = max_abs_curvature(*forms);
          if (max_abs > result.max_abs_curvature) {
            result.max_abs_curvature = max_abs;
            result.max_u = u.nodes[a];
            result.max_v = v.nodes[b];
          }
        }
      }
    }
  }
  return result;
}

}  // namespace analysis

FairnessReport measure_fairness(const PatchSet& patches, const FairnessOptions& options) {
  analysis::validate_patches(patches);
  const spline::QuadratureRule rule = spline::gauss_legendre(options.quadrature_order);
  FairnessReport report;
  report.quadrature_order = options.quadrature_order;
  report.patches.resize(patches.patches.size());
  tbb::parallel_for(std::size_t{0}, patches.patches.size(), [&](std::size_t p) {
    report.patches[p] = analysis::patch_fairness(patches.patches[p].surface, rule);
  });
  for (std::size_t p = 0; p < report.patches.size(); ++p) {
    const PatchFairness& patch = report.patches[p];
    report.area += patch.area;
    report.thin_plate_energy += patch.thin_plate_energy;
    report.singular_nodes += patch.singular_nodes;
    if (!report.max_curvature_patch.valid() || patch.max_abs_curvature > report.max_abs_curvature) {
      report.max_abs_curvature = patch.max_abs_curvature;
      report.max_curvature_patch = PatchId(p);
    }
  }
  return report;
}

}  // namespace meshspline
