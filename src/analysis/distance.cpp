#include "meshspline/distance.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "analysis/patch_bounds.hpp"
#include "analysis/validate_patches.hpp"
#include "meshspline/error.hpp"
#include "spline/span_quadrature.hpp"

namespace meshspline {
namespace {

struct PatchDistance {
  int samples = 0;
  double max = 0;
  double u = 0;
  double v = 0;
  double squared_integral = 0;
  double area = 0;
};

// Parameters of a uniform grid with `per_span` intervals on every span, ends included.
std::vector<double> grid_parameters(const std::vector<double>& breaks, int per_span) {
  std::vector<double> params;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    for (int k = 0; k < per_span; ++k) {
      params.push_back(breaks[i] + (breaks[i + 1] - breaks[i]) * k / per_span);
    }
  }
  params.push_back(breaks.back());
  return params;
}

PatchDistance measure_patch(const BSplineSurface& surface, const AnalyticSurface& target,
                            const spline::QuadratureRule& rule, int per_span) {
  PatchDistance result;
  const std::vector<double> us = grid_parameters(
      spline::breakpoints(surface.knots_u(), surface.u_start(), surface.u_end()), per_span);
  const std::vector<double> vs = grid_parameters(
      spline::breakpoints(surface.knots_v(), surface.v_start(), surface.v_end()), per_span);
  for (double u : us) {
    for (double v : vs) {
      const double d = distance_to(target, surface.evaluate(u, v));
      ++result.samples;
      if (d > result.max || result.samples == 1) {
        result.max = d;
        result.u = u;
        result.v = v;
      }
    }
  }
  for (const spline::QuadratureNode& node : spline::span_quadrature(surface, rule)) {
    const SurfacePartials d = surface.derivatives(node.u, node.v, 1, 1);
    const double area = node.weight * d(1, 0).cross(d(0, 1)).norm();
    const double distance = distance_to(target, d(0, 0));
    result.area += area;
    result.squared_integral += area * distance * distance;
  }
  return result;
}

double size_of(const AnalyticSurface& surface, const PatchSet& patches) {
  if (const auto* s = std::get_if<Sphere>(&surface)) return s->radius;
  if (const auto* t = std::get_if<Torus>(&surface)) return t->minor_radius;
  if (const auto* c = std::get_if<Cylinder>(&surface)) return c->radius;
  return analysis::control_point_diagonal(patches);
}

}  // namespace

DistanceReport measure_distance(const PatchSet& patches, const AnalyticSurface& surface,
                                const DistanceOptions& options) {
  validate(surface);
  analysis::validate_patches(patches);
  if (options.samples_per_span < 1 || options.samples_per_span > 64) {
    throw InputError("samples per span must lie in 1..64, got " +
                     std::to_string(options.samples_per_span));
  }
  const spline::QuadratureRule rule = spline::gauss_legendre(options.samples_per_span);
  std::vector<PatchDistance> results(patches.patches.size());
  tbb::parallel_for(std::size_t{0}, patches.patches.size(), [&](std::size_t p) {
    results[p] = measure_patch(patches.patches[p].surface, surface, rule, options.samples_per_span);
  });
  DistanceReport report;
  report.size = size_of(surface, patches);
  double squared_integral = 0;
  double area = 0;
  for (std::size_t p = 0; p < results.size(); ++p) {
    report.samples += results[p].samples;
    squared_integral += results[p].squared_integral;
    area += results[p].area;
    if (!report.worst_patch.valid() || results[p].max > report.max_abs) {
      report.max_abs = results[p].max;
      report.worst_patch = PatchId(p);
      report.worst_u = results[p].u;
      report.worst_v = results[p].v;
    }
  }
  report.rms_abs = area > 0 ? std::sqrt(squared_integral / area) : 0.0;
  if (report.size > 0) {
    report.max_rel = report.max_abs / report.size;
    report.rms_rel = report.rms_abs / report.size;
  }
  return report;
}

}  // namespace meshspline
