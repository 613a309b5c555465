// The extension meshspline._meshspline, which the package meshspline (python/meshspline/)
// exports: meshes and points in as numpy arrays, spline results out, with the checker's figures
// as a dict (the JSON of `meshspline check --json`) and results written and read by extension.
// InputError becomes meshspline.InputError (a ValueError) with the same message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/decimal.hpp"
#include "biquartic/idw_build.hpp"
#include "mesh/bounding_box.hpp"
#include "mesh/corner_normals.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/clough_tocher_patches.hpp"
#include "meshspline/clough_tocher_result.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_repair.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/result_io.hpp"
#include "meshspline/shape.hpp"
#include "meshspline/surface_samples.hpp"

namespace py = pybind11;

namespace meshspline::python {
namespace {

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (n, columns) array of doubles, every entry finite; `what` names it in messages.
Rows rows_of(const py::object& object, py::ssize_t columns, const std::string& what) {
  const Rows array = Rows::ensure(object);
  if (!array || array.ndim() != 2 || array.shape(1) != columns)
    throw InputError(what + " must be an array of shape (n, " + std::to_string(columns) + ")");
  const auto a = array.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < columns; ++j)
      if (!std::isfinite(a(i, j)))
        throw InputError(what + " row " + std::to_string(i) + " is not finite");
  return array;
}

std::vector<Eigen::Vector3d> points_of(const Rows& array) {
  const auto a = array.unchecked<2>();
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) points[i] = {a(i, 0), a(i, 1), a(i, 2)};
  return points;
}

// A read-only (n, 3) view of the points; `owner` keeps their memory alive.
py::array_t<double> view_of(const std::vector<Eigen::Vector3d>& points, const py::handle& owner) {
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
  py::array_t<double> view({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}},
                           {py::ssize_t{sizeof(Eigen::Vector3d)}, py::ssize_t{sizeof(double)}},
                           points.empty() ? nullptr : points.front().data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

py::array_t<double> array_of(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> array({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto a = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int j = 0; j < 3; ++j) a(static_cast<py::ssize_t>(i), j) = points[i][j];
  return array;
}

// Mesh: a polygon soup (positions, faces as vertex-index lists, normals per vertex).
PolygonSoup soup_of(const py::object& positions, const std::vector<std::vector<long>>& faces,
                    const py::object& normals) {
  PolygonSoup soup;
  soup.positions = points_of(rows_of(positions, 3, "positions"));
  const std::size_t n = soup.positions.size();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].size() < 3)
      throw InputError("face " + std::to_string(f) + " has " + std::to_string(faces[f].size()) +
                       " corners; a face needs at least 3");
    std::vector<VertexId> face;
    for (const long v : faces[f]) {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
        throw InputError("face " + std::to_string(f) + " uses vertex " + std::to_string(v) +
                         " but there are " + std::to_string(n) + " vertices (indices from 0)");
      face.emplace_back(static_cast<std::size_t>(v));
    }
    soup.faces.push_back(std::move(face));
  }
  if (!normals.is_none()) {
    soup.normals = points_of(rows_of(normals, 3, "normals"));
    if (soup.normals.size() != n)
      throw InputError("normals has " + std::to_string(soup.normals.size()) + " rows for " +
                       std::to_string(n) + " vertices");
    for (const std::vector<VertexId>& face : soup.faces) {
      std::vector<std::int32_t>& corners = soup.corner_normals.emplace_back();
      for (const VertexId v : face) corners.push_back(static_cast<std::int32_t>(v.index()));
    }
  }
  return soup;
}

// The file's corner normals averaged per vertex (zero rows where it gives none), or None.
py::object vertex_normals_of(const PolygonSoup& soup) {
  if (soup.corner_normals.empty()) return py::none();
  std::vector<mesh::CornerNormal> corners;
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (std::size_t k = 0; k < soup.faces[f].size(); ++k)
      if (const std::int32_t n = soup.corner_normals[f][k]; n >= 0)
        corners.push_back({soup.faces[f][k].index(), soup.normals[static_cast<std::size_t>(n)]});
  return array_of(mesh::average_corner_normals(soup.positions.size(), corners).normals);
}

// A PatchSet with what it was built from: the input mesh's vertices and normals (for the
// interpolation figures and D, as `check --mesh` does) and the build's own figures.
struct Result {
  PatchSet patches;
  std::vector<Eigen::Vector3d> mesh_positions;
  std::vector<Eigen::Vector3d> mesh_normals;
  std::optional<PolygonSoup> mesh;  // the input, for the shape measures
  py::dict build_figures;
  std::shared_ptr<const clough_tocher::CloughTocherResult> clough_tocher;  // on first use

  const Patch& patch(py::ssize_t i) const {
    if (i < 0 || static_cast<std::size_t>(i) >= patches.patches.size())
      throw InputError("patch " + std::to_string(i) + " does not exist (" +
                       std::to_string(patches.patches.size()) + " patches)");
    return patches.patches[static_cast<std::size_t>(i)];
  }
};

// meshspline.MeshsplineWarning (a UserWarning): the category of every warning the module gives.
PyObject* warning_category() {
  static PyObject* category =
      PyErr_NewException("meshspline.MeshsplineWarning", PyExc_UserWarning, nullptr);
  return category;
}

// meshspline.InputError (a ValueError): input the library refuses, with the CLI's message.
PyObject* input_error() {
  static PyObject* error = PyErr_NewException("meshspline.InputError", PyExc_ValueError, nullptr);
  return error;
}

void warn(const std::string& message) {
  py::module_::import("warnings")
      .attr("warn")(message, py::handle(warning_category()), py::arg("stacklevel") = 1);
}

// FileNotFoundError (not ValueError) for a path that names nothing.
void require_file(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    PyErr_SetString(PyExc_FileNotFoundError, (path.string() + ": no such file").c_str());
    throw py::error_already_set();
  }
}

// Patch i as a dict: its input face and corners (-1 where the method added them), degrees,
// knots and control points (count_u, count_v, 3). Negative i counts from the end.
py::dict patch_dict(const Result& r, py::ssize_t i) {
  const auto n = static_cast<py::ssize_t>(r.patches.patches.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error("patch index out of range");
  const Patch& patch = r.patches.patches[static_cast<std::size_t>(i)];
  const BSplineSurface& s = patch.surface;
  const auto id = [](auto handle) {
    return handle.valid() ? static_cast<long>(handle.value) : -1L;
  };
  py::list corners;
  for (const VertexId v : patch.corners) corners.append(id(v));
  py::array_t<double> points({s.count_u(), s.count_v(), 3});
  auto a = points.mutable_unchecked<3>();
  for (int u = 0; u < s.count_u(); ++u)
    for (int v = 0; v < s.count_v(); ++v)
      for (int c = 0; c < 3; ++c) a(u, v, c) = s.control_point(u, v)[c];
  py::dict d;
  d["face"] = id(patch.face);
  d["corners"] = corners;
  d["degree"] = py::make_tuple(s.degree_u(), s.degree_v());
  d["knots_u"] = s.knots_u();
  d["knots_v"] = s.knots_v();
  d["control_points"] = points;
  return d;
}

// normals: the build's (for check's interpolation figures); a Python warning where they are not
// the file's (describe_replaced_normals), and their count in the figures.
Result mesh_result(PatchSet patches, const PolygonSoup& soup, const PolyMesh& mesh,
                   const VertexNormals& normals, NormalPolicy policy, py::dict figures) {
  const std::string replaced =
      describe_replaced_normals(normals.replaced, mesh.num_vertices(), soup, policy);
  if (!replaced.empty()) warn(replaced);
  figures["replaced_normals"] = policy == NormalPolicy::kEstimated ? 0 : normals.replaced.size();
  return {std::move(patches), mesh.positions(), normals.normals, soup, std::move(figures), nullptr};
}

// The normals a build interpolates; kFile refuses normal indices the soup does not define.
VertexNormals build_normals(const PolygonSoup& soup, const PolyMesh& mesh, NormalPolicy policy) {
  require_defined_normals(soup, policy);
  return vertex_normals(mesh, policy);
}

// Seed 001 Sec. 4.1 on a quad mesh: the exact IDW patches' cubic B-spline fits, the fit error
// bounded by fit_tolerance * D (D the mesh's bounding-box diagonal), as `build --method idw`.
Result build_idw(const PolygonSoup& soup, double fit_tolerance, NormalPolicy policy) {
  if (!(fit_tolerance > 0 && std::isfinite(fit_tolerance)))
    throw InputError("fit_tol must be a number > 0, not " + base::decimal(fit_tolerance));
  const PolyMesh mesh(soup);
  const double diagonal = mesh::bounding_box_diagonal(mesh.positions());
  const VertexNormals normals = build_normals(soup, mesh, policy);
  std::optional<biquartic::IdwBuild> built;
  {
    py::gil_scoped_release release;
    built = biquartic::build_idw(mesh, normals.normals, {fit_tolerance * diagonal});
  }
  const biquartic::IdwFitSummary summary = biquartic::summarize_fits(built->fits);
  py::dict figures;
  figures["max_fit_error"] = summary.largest_error / diagonal;
  figures["min_spans"] = summary.fewest_spans;
  figures["max_spans"] = summary.most_spans;
  figures["folded_patches"] = built->folds.size();
  if (!built->folds.empty()) warn(biquartic::describe_folds(*built));
  return mesh_result(std::move(built->patches), soup, mesh, normals, policy, figures);
}

// meshspline.repair: the repaired mesh and what was done, as `meshspline repair` prints it.
py::tuple repair_mesh(const PolygonSoup& soup, double merge_tolerance) {
  RepairResult repaired;
  {
    py::gil_scoped_release release;
    repaired = repair(soup, RepairOptions{merge_tolerance});
  }
  py::dict counts;
  counts["merged_vertices"] = repaired.merged_vertices;
  counts["folded_faces"] = repaired.folded_faces;
  counts["dropped_faces"] = repaired.dropped_faces;
  counts["removed_vertices"] = repaired.removed_vertices;
  counts["reversed_faces"] = repaired.reversed_faces;
  counts["split_vertices"] = repaired.split_vertices;
  counts["actions"] = repaired.actions;
  return py::make_tuple(std::move(repaired.soup), counts);
}

Result build(const PolygonSoup& soup, const std::string& method, const std::string& tangents,
             const std::string& tangent_length, const std::string& centres, double fit_tolerance,
             const std::string& normals_name, const std::string& triangles,
             const std::string& second_cross, const std::string& interior, int threads) {
  if (threads < 0)
    throw InputError("threads must be 0 (all cores) or more, not " + std::to_string(threads));
  std::optional<tbb::global_control> limit;
  if (threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  const NormalPolicy policy = normal_policy(normals_name, "normals");
  const CoonsTangents tangent_method = coons_tangents(tangents, "tangents");
  const Triangles triangle_method = triangles_named(triangles, "triangles");
  if (tangent_length != "projection" && tangent_length != "chord")
    throw InputError("tangent_length must be 'projection' or 'chord', not '" + tangent_length +
                     "'");
  if (centres != "fitted" && centres != "paper")
    throw InputError("centres must be 'fitted' or 'paper', not '" + centres + "'");
  if (second_cross != "fair" && second_cross != "least-change")
    throw InputError("second_cross must be 'fair' or 'least-change', not '" + second_cross + "'");
  if (interior != "fair" && interior != "coons")
    throw InputError("interior must be 'fair' or 'coons', not '" + interior + "'");
  if (method == "g2" || method == "g1") {
    const CoonsOptions options{
        method == "g1" ? CoonsContinuity::kG1 : CoonsContinuity::kG2,
        tangent_method,
        tangent_length == "chord" ? CoonsTangentLength::kChord : CoonsTangentLength::kProjection,
        centres == "paper" ? CoonsCentres::kPaper : CoonsCentres::kFitted,
        policy,
        triangle_method,
        second_cross == "fair" ? CoonsSecondCross::kFair : CoonsSecondCross::kLeastChange,
        interior == "fair" ? CoonsInterior::kFair : CoonsInterior::kCoons};
    std::optional<CoonsSurface> surface;
    {
      py::gil_scoped_release release;
      surface = build_coons_surface(soup, options);
    }
    py::dict seconds;
    seconds["quadrangulation"] = surface->seconds.quadrangulation;
    seconds["vertices"] = surface->seconds.vertices;
    seconds["edges"] = surface->seconds.edges;
    seconds["faces"] = surface->seconds.faces;
    py::dict figures;
    figures["quads"] = surface->quads;
    figures["max_corner_mismatch"] = surface->max_corner_mismatch;
    figures["max_compatibility_residual"] = surface->max_compatibility_residual;
    figures["seconds"] = seconds;
    const PolyMesh mesh(soup);
    return mesh_result(std::move(surface->patches), soup, mesh, vertex_normals(mesh, policy),
                       policy, figures);
  }
  if (method == "biquartic" || method == "bicubic") {
    const PolyMesh mesh(soup);
    const VertexNormals normals = build_normals(soup, mesh, policy);
    std::optional<BiquarticSurface> surface;
    {
      py::gil_scoped_release release;
      surface = build_biquartic_surface(
          mesh, normals.normals,
          method == "bicubic" ? BiquarticKind::kBicubic : BiquarticKind::kBiquartic,
          triangle_method);
    }
    py::dict figures;
    figures["max_g1_residual"] = surface->max_g1_residual;
    figures["min_rank"] = surface->min_rank;
    figures["folded_patches"] = surface->folds.size();
    if (const std::string folds = describe_folds(*surface); !folds.empty()) warn(folds);
    return mesh_result(std::move(surface->patches), soup, mesh, normals, policy, figures);
  }
  if (method == "idw") return build_idw(soup, fit_tolerance, policy);
  throw InputError("method '" + method +
                   "' is not known for meshes (g2, g1, biquartic, bicubic, idw)");
}

template <class T>
py::dict energy_figures(const clough_tocher::BuildResult<T>& built) {
  py::dict figures;
  figures["triangles"] = built.interpolant.triangles().size();
  figures["initial_energy"] = built.initial_energy;
  if (built.swaps) {
    figures["final_energy"] = built.swaps->final_energy;
    figures["swaps"] = built.swaps->swaps;
    figures["passes"] = built.swaps->passes;
    figures["converged"] = built.swaps->converged;
  }
  return figures;
}

Result build_points(const py::object& array, const std::string& method,
                    const std::string& triangulation, const std::string& mode) {
  using clough_tocher::TriangulationMethod;
  if (method != "ct") throw InputError("method '" + method + "' is not known for points (ct)");
  if (triangulation != "delaunay" && triangulation != "ddt")
    throw InputError("triangulation must be 'delaunay' or 'ddt', not '" + triangulation + "'");
  if (mode != "height" && mode != "surface")
    throw InputError("mode must be 'height' or 'surface', not '" + mode + "'");
  const std::vector<Eigen::Vector3d> points = points_of(rows_of(array, 3, "points"));
  const TriangulationMethod how =
      triangulation == "ddt" ? TriangulationMethod::kDataDependent : TriangulationMethod::kDelaunay;
  Result result;
  if (mode == "height") {
    std::optional<clough_tocher::BuildResult<double>> built;
    {
      py::gil_scoped_release release;
      built = clough_tocher::build_height_field(points, how);
    }
    result.patches = clough_tocher::height_field_patches(built->interpolant, built->method);
    result.build_figures = energy_figures(*built);
  } else {
    std::optional<clough_tocher::BuildResult<Eigen::Vector3d>> built;
    {
      py::gil_scoped_release release;
      built = clough_tocher::build_surface(points, how);
    }
    result.patches = clough_tocher::surface_patches(built->interpolant, built->method);
    result.build_figures = energy_figures(*built);
  }
  return result;
}

// The checker's report, shape included, as `meshspline check --json` writes it (with --mesh when
// the result was built from one here).
py::object check(const Result& r, int samples) {
  if (samples < 33)
    throw InputError("samples must be at least 33 (both ends included), got " +
                     std::to_string(samples));
  ContinuityOptions options;
  options.samples = samples;
  std::string text;
  {
    py::gil_scoped_release release;
    if (r.mesh_positions.empty()) {
      text = to_json(check_continuity(r.patches, options), measure_shape(r.patches, nullptr));
    } else {
      options.diagonal = mesh::bounding_box_diagonal(r.mesh_positions);
      text = to_json(check_continuity(r.patches, r.mesh_positions, r.mesh_normals, options),
                     measure_shape_against_subdivision(r.patches, *r.mesh));
    }
  }
  return py::module_::import("json").attr("loads")(text);
}

// Partials d^(k+l) S / du^k dv^l for k, l <= order as an (order + 1, order + 1, 3) array.
// u and v scalars or arrays of one shape: the partials at each (u, v) of patch i, of shape
// u.shape + (order + 1, order + 1, 3).
py::array_t<double> evaluate(const Result& r, py::ssize_t i, const py::object& u_given,
                             const py::object& v_given, int order) {
  const BSplineSurface& s = r.patch(i).surface;
  if (order < 0 || order > SurfacePartials::kMaxOrder)
    throw InputError("order must be 0 .. " + std::to_string(SurfacePartials::kMaxOrder));
  using Values = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Values us = Values::ensure(u_given), vs = Values::ensure(v_given);
  if (!us || !vs) throw InputError("u and v must be numbers or arrays of numbers");
  if (us.ndim() != vs.ndim() || !std::equal(us.shape(), us.shape() + us.ndim(), vs.shape()))
    throw InputError("u and v must have the same shape");
  std::vector<py::ssize_t> shape(us.shape(), us.shape() + us.ndim());
  for (const py::ssize_t n : {order + 1, order + 1, 3}) shape.push_back(n);
  py::array_t<double> partials(shape);
  double* out = partials.mutable_data();
  for (py::ssize_t m = 0; m < us.size(); ++m) {
    const double u = us.data()[m], v = vs.data()[m];
    if (!(u >= s.u_start() && u <= s.u_end() && v >= s.v_start() && v <= s.v_end()))
      throw InputError("(u, v) = (" + base::decimal(u) + ", " + base::decimal(v) +
                       ") is outside patch " + std::to_string(i) + "'s domain [" +
                       base::decimal(s.u_start()) + ", " + base::decimal(s.u_end()) + "] x [" +
                       base::decimal(s.v_start()) + ", " + base::decimal(s.v_end()) + "]");
    const SurfacePartials d = s.derivatives(u, v, order, order);
    for (int k = 0; k <= order; ++k)
      for (int l = 0; l <= order; ++l)
        for (int c = 0; c < 3; ++c) *out++ = d(k, l)[c];
  }
  return partials;
}

// The arrays of the samples by name ("P", "Pu", "Pv", "N", "Puu", "Puv", "Pvv"), each of the
// given leading shape and a last axis of 3; each owns its vector, moved into a capsule.
py::dict sample_arrays(SurfaceSamples samples, const std::vector<py::ssize_t>& shape) {
  py::dict arrays;
  const auto add = [&](const char* name, std::vector<Eigen::Vector3d>& values) {
    auto* owned = new std::vector<Eigen::Vector3d>(std::move(values));
    const py::capsule owner(owned,
                            [](void* p) { delete static_cast<std::vector<Eigen::Vector3d>*>(p); });
    std::vector<py::ssize_t> full = shape;
    full.push_back(3);
    arrays[name] =
        py::array_t<double>(full, owned->empty() ? nullptr : owned->front().data(), owner);
  };
  add("P", samples.point);
  if (samples.derivatives >= 1) {
    add("Pu", samples.su);
    add("Pv", samples.sv);
    add("N", samples.normal);
  }
  if (samples.derivatives == 2) {
    add("Puu", samples.suu);
    add("Puv", samples.suv);
    add("Pvv", samples.svv);
  }
  return arrays;
}

py::dict sample_grid_of(const Result& r, int k, int derivatives) {
  const PatchSetSource source(r.patches);
  SurfaceSamples samples;
  {
    const py::gil_scoped_release release;
    samples = sample_grid(source, k, derivatives);
  }
  const auto n = static_cast<py::ssize_t>(r.patches.patches.size());
  return sample_arrays(std::move(samples), {n, k, k});
}

py::dict evaluate_many_of(const Result& r, const py::object& patch_ids, const py::object& u,
                          const py::object& v, int derivatives) {
  const py::array given = py::array::ensure(patch_ids);
  if (given && given.size() > 0 && given.dtype().kind() != 'i' && given.dtype().kind() != 'u')
    throw InputError("evaluate_many: patch ids must be integers");
  const auto ids =
      py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(patch_ids);
  const auto us = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(u);
  const auto vs = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  if (!ids || !us || !vs || ids.ndim() != 1 || us.ndim() != 1 || vs.ndim() != 1)
    throw InputError("evaluate_many takes three 1-D sequences: patch ids, u and v");
  std::vector<PatchId> patches;
  patches.reserve(static_cast<std::size_t>(ids.size()));
  for (py::ssize_t m = 0; m < ids.size(); ++m) {
    const long long id = ids.at(m);
    if (id < 0 || id > std::numeric_limits<std::uint32_t>::max() - 1)
      throw InputError("sample " + std::to_string(m) + ": patch " + std::to_string(id) +
                       " does not exist (" + std::to_string(r.patches.patches.size()) +
                       " patches)");
    patches.emplace_back(static_cast<std::size_t>(id));
  }
  const PatchSetSource source(r.patches);
  SurfaceSamples samples;
  {
    const py::gil_scoped_release release;
    samples = evaluate_many(source, patches, std::span<const double>(us.data(), us.size()),
                            std::span<const double>(vs.data(), vs.size()), derivatives);
  }
  return sample_arrays(std::move(samples), {static_cast<py::ssize_t>(patches.size())});
}

py::tuple domain(const Result& r, py::ssize_t i) {
  const BSplineSurface& s = r.patch(i).surface;
  return py::make_tuple(s.u_start(), s.u_end(), s.v_start(), s.v_end());
}

// Values (m,) and gradients (m, 2) of a Clough-Tocher height field; NaN outside its
// triangulation.
py::tuple value_and_gradient(Result& r, const py::object& xy) {
  using clough_tocher::CloughTocherResult;
  if (!r.clough_tocher) {
    if (r.patches.method.rfind(clough_tocher::kHeightFieldMethodPrefix, 0) != 0)
      throw InputError(
          "value_and_gradient needs a Clough-Tocher height field (method 'ct', mode "
          "'height'); this result's method is '" +
          r.patches.method + "'");
    r.clough_tocher = std::make_shared<const CloughTocherResult>(r.patches);
  }
  const Rows points = rows_of(xy, 2, "xy");
  const auto p = points.unchecked<2>();
  const py::ssize_t m = p.shape(0);
  py::array_t<double> values(m);
  py::array_t<double> gradients({m, py::ssize_t{2}});
  auto f = values.mutable_unchecked<1>();
  auto g = gradients.mutable_unchecked<2>();
  {
    py::gil_scoped_release release;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (py::ssize_t i = 0; i < m; ++i) {
      const auto s = r.clough_tocher->evaluate(Eigen::Vector2d(p(i, 0), p(i, 1)));
      f(i) = s ? s->value : nan;
      g(i, 0) = s ? s->gradient.x() : nan;
      g(i, 1) = s ? s->gradient.y() : nan;
    }
  }
  return py::make_tuple(values, gradients);
}

void write_to(const Result& r, const std::filesystem::path& path, int samples, bool ascii,
              const std::string& source) {
  py::gil_scoped_release release;
  ResultFileOptions options;
  options.source = source;
  options.samples = samples;
  options.ascii = ascii;
  write_result(r.patches, path, options);
}

}  // namespace
}  // namespace meshspline::python

PYBIND11_MODULE(_meshspline, m) {
  using namespace meshspline;
  using namespace meshspline::python;
  m.doc() = "Smooth spline surfaces through polygon meshes and scattered points (meshspline).";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      PyErr_SetString(input_error(), e.what());
    }
  });

  py::class_<PolygonSoup>(m, "Mesh", "A polygon mesh: positions, faces, optional vertex normals.")
      .def(py::init(&soup_of), py::arg("positions"), py::arg("faces"),
           py::arg("normals") = py::none(),
           "positions (n, 3); faces: lists of vertex indices (from 0), counter-clockwise seen "
           "from outside; normals (n, 3) or None")
      .def_property_readonly(
          "positions",
          [](py::object self) { return view_of(self.cast<const PolygonSoup&>().positions, self); },
          "(n, 3) read-only view")
      .def_property_readonly(
          "faces",
          [](const PolygonSoup& s) {
            py::list faces;
            for (const std::vector<VertexId>& face : s.faces) {
              py::list corners;
              for (const VertexId v : face) corners.append(v.index());
              faces.append(corners);
            }
            return faces;
          },
          "list of vertex-index lists")
      .def_property_readonly("normals", &vertex_normals_of,
                             "(n, 3) unit normals per vertex from the file (zero rows where it "
                             "gives none), or None")
      .def("__repr__", [](const PolygonSoup& s) {
        return "<meshspline.Mesh " + std::to_string(s.positions.size()) + " vertices, " +
               std::to_string(s.faces.size()) + " faces>";
      });

  m.attr("__version__") = MESHSPLINE_VERSION;
  m.attr("MeshsplineWarning") = py::handle(warning_category());
  m.attr("InputError") = py::handle(input_error());

  py::class_<Result>(m, "Result", "Spline patches built or read back, with the checker's figures.")
      .def_property_readonly("patch_count",
                             [](const Result& r) { return r.patches.patches.size(); })
      .def("__len__", [](const Result& r) { return r.patches.patches.size(); })
      .def("__getitem__", &patch_dict, py::arg("patch"),
           "patch i as a dict: face, corners (input vertex ids, -1 where added), degree, knots_u, "
           "knots_v, control_points (count_u, count_v, 3)")
      .def_property_readonly("method", [](const Result& r) { return r.patches.method; })
      .def_readonly("build_figures", &Result::build_figures,
                    "figures of the construction (empty for a result read from a file)")
      .def("domain", &domain, py::arg("patch"), "(u_start, u_end, v_start, v_end)")
      .def("evaluate", &evaluate, py::arg("patch"), py::arg("u"), py::arg("v"),
           py::arg("order") = 1,
           "partials d[k, l] = d^(k+l) S / du^k dv^l, k, l <= order: an (order + 1, order + 1, "
           "3) array; d[0, 0] is the point. u and v may be arrays of one shape: then "
           "u.shape + (order + 1, order + 1, 3)")
      .def("sample_grid", &sample_grid_of, py::arg("k"), py::kw_only(), py::arg("derivatives") = 0,
           "every patch on a k x k grid of its domain (fractions i / (k - 1)), evaluated in C++ "
           "on all threads: a dict of arrays of shape (patches, k, k, 3), 'P' the points at "
           "[p, i, j] = S(u_i, v_j); with derivatives 1 also 'Pu', 'Pv' and the unit normals 'N' "
           "(zero where S_u x S_v vanishes); with 2 also 'Puu', 'Puv', 'Pvv'")
      .def("evaluate_many", &evaluate_many_of, py::arg("patch_ids"), py::arg("u"), py::arg("v"),
           py::kw_only(), py::arg("derivatives") = 0,
           "sample m of patch patch_ids[m] at (u[m], v[m]) in that patch's domain: the dict of "
           "sample_grid with arrays of shape (m, 3)")
      .def("check", &check, py::kw_only(), py::arg("samples") = 33,
           "the continuity report as a dict (the JSON of meshspline check --json, with --mesh "
           "for a result built from a mesh)")
      .def("value_and_gradient", &value_and_gradient, py::arg("xy"),
           "Clough-Tocher height field: values (m,) and gradients (m, 2) at the points xy (m, "
           "2); NaN outside the triangulation")
      .def("write", &write_to, py::arg("path"), py::kw_only(), py::arg("samples") = 9,
           py::arg("ascii") = false, py::arg("source") = "",
           "write by extension: .msp, .mspb, .step/.stp, .igs/.iges, .obj/.ply (samples x "
           "samples vertices per patch, sampled from the B-splines)")
      .def("__repr__", [](const Result& r) {
        return "<meshspline.Result " + r.patches.method + ", " +
               std::to_string(r.patches.patches.size()) + " patches>";
      });

  m.def(
      "read_mesh",
      [](const std::filesystem::path& path) {
        require_file(path);
        return read_polygon_soup(path);
      },
      py::arg("path"), "read OBJ, OFF, PLY or STL");
  m.def("repair", &repair_mesh, py::arg("mesh"), py::arg("merge_tolerance") = kMergeRelTolerance,
        "(repaired Mesh, counts): merges vertices closer than merge_tolerance * the bounding-box "
        "diagonal, folds or drops degenerate faces, removes unused vertices and orients the faces "
        "consistently (splitting non-manifold vertices), as `meshspline repair` does; counts has "
        "merged_vertices, folded_faces, dropped_faces, removed_vertices, reversed_faces, "
        "split_vertices and actions (one line per repair that changed something)");
  m.def("build", &build, py::arg("mesh"), py::arg("method") = "g2", py::arg("tangents") = "spread",
        py::arg("tangent_length") = "chord", py::arg("centres") = "fitted",
        py::arg("fit_tol") = 1e-4, py::arg("normals") = "auto", py::arg("triangles") = "paired",
        py::arg("second_cross") = "least-change", py::arg("interior") = "fair",
        py::arg("threads") = 0,
        "spline surface through a mesh: g2, g1 (Coons, closed meshes; tangents 'spread' "
        "(default: the star's corner angles in proportion), 'revolution' (Sec. 4) or 'classic' "
        "(Eq. 10); tangent_length "
        "'chord' (default) or 'projection' (Eq. 10); centres 'fitted' (default) or 'paper' (Sec. "
        "5.1)), biquartic, bicubic, idw (quad meshes: cubic "
        "B-spline fits of the IDW patches, fit error below fit_tol * the bounding-box diagonal); "
        "g2, g1, biquartic, bicubic: triangles 'paired' (default: pairs that make a well-shaped "
        "quad merged first) or 'split' (three quads each, Sec. 5.1); "
        "normals 'auto' (default: the file's where usable, less than 90 degrees from every face "
        "at the vertex, estimated elsewhere with a warning), 'file' or 'estimated'; g2: "
        "second_cross 'least-change' (default: Sec. 6.6) or 'fair' (the free parts of the second "
        "cross-boundary derivatives at the patch corners make each Coons patch as fair as they "
        "can); "
        "g2, g1: interior 'fair' (default: the control points inside the bands that continuity "
        "fixes minimize a thin-plate energy where the patch then bends less) or 'coons' (as the "
        "Coons Boolean sum of Sec. 6.7 fills them); threads: at most this many (0: all cores), as "
        "the command line's --threads");
  m.def("build_points", &build_points, py::arg("points"), py::arg("method") = "ct",
        py::arg("triangulation") = "delaunay", py::arg("mode") = "height",
        "Clough-Tocher surface through points (n, 3): mode 'height' (z = f(x, y)) or 'surface'");
  m.def(
      "read_result",
      [](const std::filesystem::path& path) {
        require_file(path);
        Result result;
        result.patches = read_result(path);
        return result;
      },
      py::arg("path"), "read a result: .msp, .mspb, .step/.stp, .igs/.iges");
}
