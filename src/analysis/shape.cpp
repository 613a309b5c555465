#include "meshspline/shape.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "analysis/grid_jets.hpp"
#include "analysis/patch_fairness.hpp"
#include "analysis/reference_quad.hpp"
#include "analysis/triangle_tree.hpp"
#include "analysis/validate_patches.hpp"
#include "analysis/visit_isolated.hpp"
#include "base/parallel_for_lowest_error.hpp"
#include "mesh/bounding_box.hpp"
#include "mesh/unused_vertices.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/subdivision_curvature_samples.hpp"

namespace meshspline {
namespace {

using Eigen::Vector3d;

// Input mesh triangles sampled this finely (points per side - 1) for the mesh-to-surface side.
constexpr int kMeshSampling = 4;
// The tessellation of the patches that side measures to: at most this many triangles in all,
// and at most kMostTessellationIntervals intervals per patch side.
constexpr std::size_t kMostTessellationTriangles = std::size_t{1} << 20;
constexpr int kMostTessellationIntervals = 4;

void validate(const CurvatureSampling& sampling) {
  if (sampling.grid < 1 || sampling.grid > 256)
    throw InputError("curvature sampling: grid must lie in 1..256, got " +
                     std::to_string(sampling.grid));
  if (sampling.quadrature_order < 1 || sampling.quadrature_order > 64)
    throw InputError("curvature sampling: quadrature order must lie in 1..64, got " +
                     std::to_string(sampling.quadrature_order));
}

// The parameters of the sample grid along [start, end]: the ends, and between them the m cell
// centres (i + 1/2) / m of CurvatureSampling.
std::vector<double> grid_parameters(int m, double start, double end) {
  std::vector<double> t{start};
  for (int i = 0; i < m; ++i) t.push_back(start + (end - start) * (i + 0.5) / m);
  t.push_back(end);
  return t;
}

// One patch's kh samples (cell centres, v outer, u inner) and energy, and the positions of the
// whole (m + 2)^2 grid, row a at v = vs[a], column b at u = us[b].
struct PatchCurvature {
  std::vector<double> kh;
  int singular = 0;
  PatchFairness fairness;
  std::vector<Vector3d> grid;
};

PatchCurvature patch_curvature(const BSplineSurface& s, double h, int m,
                               const spline::QuadratureRule& rule) {
  PatchCurvature result;
  const std::vector<double> us = grid_parameters(m, s.u_start(), s.u_end());
  const std::vector<double> vs = grid_parameters(m, s.v_start(), s.v_end());
  const std::vector<SurfaceJet> jets = analysis::grid_jets(s, us, vs);
  const int n = m + 2;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const SurfaceJet& jet = jets[static_cast<std::size_t>(a * n + b)];
      result.grid.push_back(jet.point);
      if (a == 0 || b == 0 || a == n - 1 || b == n - 1) continue;
      const std::optional<FundamentalForms> forms = fundamental_forms(jet);
      if (forms)
        result.kh.push_back(analysis::max_abs_curvature(*forms) * h);
      else
        ++result.singular;
    }
  }
  result.fairness = analysis::patch_fairness(s, rule);
  return result;
}

// Every patch, in parallel, each visited once; the error of the lowest patch is thrown.
template <class Function>
void for_each_patch(const PatchSource& source, const Function& function) {
  base::parallel_for_lowest_error(source.size(), [&](std::size_t p) {
    analysis::visit_isolated(source, PatchId(p), [&](const Patch& patch) {
      analysis::validate_patch(patch, p);
      function(p, patch);
    });
  });
}

void require_sizes(const PatchSource& patches, std::span<const double> h) {
  if (h.size() != patches.size())
    throw InputError("curvature samples: " + std::to_string(h.size()) + " face sizes for " +
                     std::to_string(patches.size()) + " patches");
}

// The per-patch figures gathered in patch order.
struct Gathered {
  CurvatureSamples samples;
  PatchId kh_worst;
};

Gathered gather(std::vector<PatchCurvature>& patches) {
  Gathered result;
  double largest = -1;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    PatchCurvature& patch = patches[p];
    result.samples.kh.insert(result.samples.kh.end(), patch.kh.begin(), patch.kh.end());
    result.samples.singular += patch.singular;
    result.samples.thin_plate_energy += patch.fairness.thin_plate_energy;
    result.samples.area += patch.fairness.area;
    for (const double kh : patch.kh) {
      if (kh > largest) {
        largest = kh;
        result.kh_worst = PatchId(p);
      }
    }
    patch.kh = {};
  }
  return result;
}

// Grid indices 0 = i_0 < ... < i_k = n - 1 of the tessellation, k intervals.
std::vector<int> tessellation_indices(int n, std::size_t patches) {
  const double fit = std::sqrt(static_cast<double>(kMostTessellationTriangles) /
                               (2.0 * static_cast<double>(std::max<std::size_t>(patches, 1))));
  const int k = std::clamp(static_cast<int>(fit), 1, std::min(kMostTessellationIntervals, n - 1));
  std::vector<int> indices;
  for (int i = 0; i <= k; ++i)
    indices.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (n - 1) / k)));
  return indices;
}

std::vector<analysis::Triangle> tessellation(const std::vector<Vector3d>& grid, int n,
                                             const std::vector<int>& indices) {
  std::vector<analysis::Triangle> triangles;
  const auto at = [&](std::size_t a, std::size_t b) {
    return grid[static_cast<std::size_t>(indices[a] * n + indices[b])];
  };
  for (std::size_t a = 0; a + 1 < indices.size(); ++a) {
    for (std::size_t b = 0; b + 1 < indices.size(); ++b) {
      triangles.push_back({at(a, b), at(a, b + 1), at(a + 1, b + 1)});
      triangles.push_back({at(a, b), at(a + 1, b + 1), at(a + 1, b)});
    }
  }
  return triangles;
}

// The input mesh numbered as the builders number its vertices in Patch::corners and
// Patch::face_corners (PolyMesh drops the vertices no face uses), for the per-patch references.
std::optional<PolygonSoup> numbered_as_built(const PolygonSoup* mesh) {
  if (mesh == nullptr) return std::nullopt;
  return mesh::without_unused_vertices(*mesh);
}

}  // namespace

std::vector<double> patch_face_sizes(const PatchSource& patches, const PolygonSoup* mesh) {
  const std::optional<PolygonSoup> numbered = numbered_as_built(mesh);
  std::vector<double> h(patches.size());
  for_each_patch(patches, [&](std::size_t p, const Patch& patch) {
    h[p] = analysis::face_size(patch, analysis::surface_corners(patch.surface),
                               numbered ? &*numbered : nullptr);
  });
  return h;
}

CurvatureSamples patch_curvature_samples(const PatchSource& patches, std::span<const double> h,
                                         const CurvatureSampling& sampling) {
  validate(sampling);
  require_sizes(patches, h);
  const spline::QuadratureRule rule = spline::gauss_legendre(sampling.quadrature_order);
  std::vector<PatchCurvature> measured(patches.size());
  for_each_patch(patches, [&](std::size_t p, const Patch& patch) {
    measured[p] = patch_curvature(patch.surface, h[p], sampling.grid, rule);
    measured[p].grid = {};
  });
  return gather(measured).samples;
}

CurvatureSamples patch_curvature_samples(const PatchSet& patches, std::span<const double> h,
                                         const CurvatureSampling& sampling) {
  return patch_curvature_samples(PatchSetSource(patches), h, sampling);
}

ShapeReport measure_shape(const PatchSource& patches, const PolygonSoup* mesh,
                          const CurvatureSamples* reference, const CurvatureSampling& sampling) {
  validate(sampling);
  const std::optional<PolygonSoup> numbered = numbered_as_built(mesh);
  const spline::QuadratureRule rule = spline::gauss_legendre(sampling.quadrature_order);
  const std::size_t count = patches.size();
  const int n = sampling.grid + 2;
  const std::vector<int> indices = tessellation_indices(n, count);
  std::unique_ptr<analysis::TriangleTree> mesh_tree;
  std::vector<std::vector<analysis::Triangle>> face_triangles;
  if (mesh != nullptr && !mesh->faces.empty()) {
    face_triangles = analysis::face_triangles(*mesh);
    std::vector<analysis::Triangle> all;
    for (const std::vector<analysis::Triangle>& f : face_triangles)
      all.insert(all.end(), f.begin(), f.end());
    mesh_tree = std::make_unique<analysis::TriangleTree>(all);
  }
  // The input face's triangles, near every point of a patch standing on it.
  const auto near_face = [&](FaceId f) {
    return f.valid() && f.index() < face_triangles.size() ? face_triangles[f.index()]
                                                          : std::vector<analysis::Triangle>();
  };

  ShapeReport report;
  report.patches = static_cast<int>(count);
  report.dev.resize(count);
  std::vector<PatchCurvature> measured(count);
  std::vector<double> to_mesh(count);
  std::vector<std::vector<analysis::Triangle>> tessellations(mesh_tree ? count : 0);
  std::vector<FaceId> faces(count);
  for_each_patch(patches, [&](std::size_t p, const Patch& patch) {
    const std::array<Vector3d, 4> corners = analysis::surface_corners(patch.surface);
    const double h = analysis::face_size(patch, corners, numbered ? &*numbered : nullptr);
    const analysis::BilinearQuad quad =
        analysis::reference_quad(patch, corners, numbered ? &*numbered : nullptr);
    PatchCurvature curvature = patch_curvature(patch.surface, h, sampling.grid, rule);
    double dev = 0;
    for (const Vector3d& point : curvature.grid) dev = std::max(dev, distance_to(quad, point));
    report.dev[p] = h > 0 ? dev / h : (dev > 0 ? std::numeric_limits<double>::infinity() : 0.0);
    if (mesh_tree) {
      to_mesh[p] = analysis::largest_distance(*mesh_tree, curvature.grid, near_face(patch.face));
      faces[p] = patch.face;
      tessellations[p] = tessellation(curvature.grid, n, indices);
    }
    curvature.grid = {};
    measured[p] = std::move(curvature);
  });

  const Gathered gathered = gather(measured);
  report.kh = percentiles(gathered.samples.kh);
  report.kh_worst = gathered.kh_worst;
  report.singular_samples = gathered.samples.singular;
  report.thin_plate_energy = gathered.samples.thin_plate_energy;
  report.area = gathered.samples.area;
  for (std::size_t p = 0; p < count; ++p) {
    if (!report.dev_worst.valid() || report.dev[p] > report.dev_max) {
      report.dev_max = report.dev[p];
      report.dev_worst = PatchId(p);
    }
  }
  report.dev_p99 = percentiles(report.dev).p99;

  if (mesh_tree && count > 0) {
    report.diagonal = mesh::bounding_box_diagonal(mesh->positions);
    // The tessellations of the patches standing on each input face are near its points.
    std::vector<std::vector<analysis::Triangle>> on_face(face_triangles.size());
    std::vector<analysis::Triangle> surface;
    for (std::size_t p = 0; p < count; ++p) {
      const std::vector<analysis::Triangle>& t = tessellations[p];
      surface.insert(surface.end(), t.begin(), t.end());
      if (faces[p].valid() && faces[p].index() < on_face.size())
        on_face[faces[p].index()].insert(on_face[faces[p].index()].end(), t.begin(), t.end());
    }
    tessellations = {};
    const analysis::TriangleTree surface_tree(surface);
    std::vector<double> to_surface_of(face_triangles.size());
    tbb::parallel_for(std::size_t{0}, face_triangles.size(), [&](std::size_t f) {
      to_surface_of[f] = analysis::largest_distance(
          surface_tree, analysis::triangle_samples(face_triangles[f], kMeshSampling), on_face[f]);
    });
    const double to_surface = *std::max_element(to_surface_of.begin(), to_surface_of.end());
    const double largest = std::max(to_surface, *std::max_element(to_mesh.begin(), to_mesh.end()));
    if (report.diagonal > 0) report.hausdorff_rel = largest / report.diagonal;
  }
  if (reference != nullptr) {
    const double kh_p99 = percentiles(reference->kh).p99;
    if (kh_p99 > 0) report.kh_p99_vs_subdivision = report.kh.p99 / kh_p99;
    if (reference->thin_plate_energy > 0)
      report.energy_vs_subdivision = report.thin_plate_energy / reference->thin_plate_energy;
  }
  return report;
}

ShapeReport measure_shape(const PatchSet& patches, const PolygonSoup* mesh,
                          const CurvatureSamples* reference, const CurvatureSampling& sampling) {
  ShapeReport report = measure_shape(PatchSetSource(patches), mesh, reference, sampling);
  report.self_intersections = find_self_intersections(patches);
  return report;
}

ShapeReport measure_shape_against_subdivision(const PatchSource& patches, const PolygonSoup& mesh,
                                              const CurvatureSampling& sampling) {
  const CurvatureSamples reference = subdivision_curvature_samples(PolyMesh(mesh), sampling);
  return measure_shape(patches, &mesh, &reference, sampling);
}

ShapeReport measure_shape_against_subdivision(const PatchSet& patches, const PolygonSoup& mesh,
                                              const CurvatureSampling& sampling) {
  const CurvatureSamples reference = subdivision_curvature_samples(PolyMesh(mesh), sampling);
  return measure_shape(patches, &mesh, &reference, sampling);
}

}  // namespace meshspline
