// meshspline build POINTS --method ct [--triangulation delaunay|ddt] [--faces INITIAL.obj]
//                  [--mode height|surface] [--resample N] -o RESULT
// meshspline build MESH [--method g2|g1] [--tangents spread|revolution|classic]
//                  [--tangent-length chord|projection] [--centres fitted|paper]
//                  [--second-cross fair|least-change] [--interior fair|coons]
//                  [--triangles paired|split] -o RESULT
// meshspline build QUADMESH --method biquartic|bicubic -o RESULT
// meshspline build QUADMESH --method idw [--fit-tol T] -o RESULT
// (g2, g1, biquartic, bicubic, idw: [--normals auto|file|estimated]; any method: [--threads N];
// a mesh: [--repair [--merge-tolerance T]])
// Each method is one function from the parsed options to a PatchSet; the command writes it.
// g2 and g1 to .msp / .mspb give a PatchSource instead, which makes each patch when asked.
#include <tbb/global_control.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/decimal.hpp"
#include "base/stopwatch.hpp"
#include "biquartic/idw_build.hpp"
#include "commands.hpp"
#include "io/write_result.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/clough_tocher_gradients.hpp"
#include "meshspline/clough_tocher_patches.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_repair.hpp"
#include "meshspline/mesh_report.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/scattered_points.hpp"
#include "meshspline/shape.hpp"
#include "repair_lines.hpp"
#include "shape_lines.hpp"

namespace meshspline::cli {
namespace {

struct BuildOptions {
  std::string input;
  std::string output;
  std::string method;  // default: g2 for a mesh file, ct for points
  // --method g2 | g1
  std::string tangents = "spread";
  std::string tangent_length = "chord";
  std::string centres = "fitted";
  std::string second_cross = "least-change";  // --method g2
  std::string interior = "fair";              // --method g2, g1
  std::string triangles = "paired";
  // --method g2 | g1 | biquartic | bicubic | idw
  std::string normals = "auto";
  // --method ct
  std::string triangulation = "delaunay";
  std::string faces;
  std::string mode = "height";
  int resample = 0;
  int samples = 9;              // .obj / .ply tessellation: samples x samples vertices per patch
  double fit_tolerance = 1e-4;  // --method idw: B-spline fit error / D
  int threads = 0;              // 0: all cores
  std::string check = "full";   // meshes: full, continuity or none
  bool repair = false;          // meshes: repair() in memory first
  double merge_tolerance = kMergeRelTolerance;
};

// What `build` measures of its result before writing it: the continuity figures and the shape
// line (full), the continuity figures only, or nothing (`check` can measure the file later).
enum class BuildCheck { kNone, kContinuity, kFull };

BuildCheck build_check(const std::string& name) {
  if (name == "full") return BuildCheck::kFull;
  if (name == "continuity") return BuildCheck::kContinuity;
  if (name == "none") return BuildCheck::kNone;
  throw InputError("--check must be full, continuity or none, not '" + name + "'");
}

void print_unchecked(BuildCheck check) {
  if (check == BuildCheck::kNone)
    std::cout << "  not checked (--check none): meshspline check RESULT --mesh INPUT measures it\n";
  else if (check == BuildCheck::kContinuity)
    std::cout << "  shape not measured (--check continuity): meshspline check RESULT --mesh INPUT "
                 "measures it\n";
}

bool has_extension(const std::string& path, const char* extension) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == extension;
}

bool is_mesh_file(const std::string& path) {
  for (const char* mesh : {".obj", ".off", ".ply", ".stl"})
    if (has_extension(path, mesh)) return true;
  return false;
}

// Points from x y z text, or the vertices of a mesh file.
std::vector<Eigen::Vector3d> read_points(const std::string& path) {
  if (is_mesh_file(path)) return read_polygon_soup(path).positions;
  return clough_tocher::read_scattered_points(path).points;
}

std::vector<clough_tocher::Triangle> read_triangles(const std::string& path,
                                                    std::size_t point_count) {
  const PolygonSoup soup = read_polygon_soup(path);
  std::vector<clough_tocher::Triangle> triangles;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    if (face.size() != 3)
      throw InputError(path + ": " + describe_face(soup, FaceId(f)) + " has " +
                       std::to_string(face.size()) + " corners; --faces needs triangles");
    for (const VertexId v : face)
      if (v.index() >= point_count)
        throw InputError(path + ": " + describe_face(soup, FaceId(f)) + " uses vertex " +
                         std::to_string(v.index() + 1) + " but there are " +
                         std::to_string(point_count) + " points");
    triangles.push_back({face[0].value, face[1].value, face[2].value});
  }
  return triangles;
}

// The input of g2, g1, biquartic, bicubic and idw; with --repair, repaired (each repair a note).
PolygonSoup read_mesh(const BuildOptions& o) {
  PolygonSoup soup = read_polygon_soup(o.input);
  if (o.repair) {
    RepairResult repaired = repair(soup, RepairOptions{o.merge_tolerance});
    for (const std::string& line : repair_lines(repaired))
      std::cerr << "meshspline: note: --repair: " << line << '\n';
    soup = std::move(repaired.soup);
  }
  require_no_zero_length_edges(soup);
  return soup;
}

// The warning line of a build whose normals are not all the file's where the file gives some.
void warn_replaced_normals(const BuildOptions& o, const std::vector<ReplacedNormal>& replaced,
                           std::size_t num_vertices, const PolygonSoup& soup) {
  const std::string text = describe_replaced_normals(replaced, num_vertices, soup,
                                                     normal_policy(o.normals, "--normals"));
  if (!text.empty()) std::cerr << "meshspline: warning: " << text << '\n';
}

// The normals biquartic, bicubic and idw interpolate (--normals), with the warning where they
// are not the file's.
std::vector<Eigen::Vector3d> interpolated_normals(const BuildOptions& o, const PolyMesh& mesh,
                                                  const PolygonSoup& soup) {
  const NormalPolicy policy = normal_policy(o.normals, "--normals");
  require_defined_normals(soup, policy);
  VertexNormals normals = vertex_normals(mesh, policy);
  warn_replaced_normals(o, normals.replaced, mesh.num_vertices(), soup);
  return std::move(normals.normals);
}

template <class Result>
void report_energy(const Result& r) {
  std::cout << "thin-plate energy (Poisson ratio 0): " << r.initial_energy
            << " on the starting triangulation";
  if (r.swaps) {
    // Hull slivers can hold nearly all of the energy, so a drop may not show in 6 digits.
    std::cout << ", " << r.swaps->final_energy << " after " << r.swaps->swaps << " edge swaps in "
              << r.swaps->passes << " passes" << (r.swaps->converged ? "" : " (pass limit reached)")
              << " (relative change " << std::setprecision(2) << std::scientific
              << (r.swaps->final_energy - r.initial_energy) / r.initial_energy << ")"
              << std::defaultfloat << std::setprecision(6);
  }
  std::cout << '\n';
}

PatchSet build_clough_tocher(const BuildOptions& o) {
  using clough_tocher::TriangulationMethod;
  if (o.triangulation != "delaunay" && o.triangulation != "ddt")
    throw InputError("--triangulation must be delaunay or ddt, not '" + o.triangulation + "'");
  const TriangulationMethod triangulation = o.triangulation == "ddt"
                                                ? TriangulationMethod::kDataDependent
                                                : TriangulationMethod::kDelaunay;
  const std::vector<Eigen::Vector3d> points = read_points(o.input);
  const std::vector<clough_tocher::Triangle> initial = o.faces.empty()
                                                           ? std::vector<clough_tocher::Triangle>{}
                                                           : read_triangles(o.faces, points.size());
  std::cout << points.size() << " points\n";
  if (o.mode == "surface") {
    if (o.resample > 0) throw InputError("--resample applies to --mode height only");
    const auto built = clough_tocher::build_surface(points, triangulation, initial);
    std::cout << built.interpolant.triangles().size() << " triangles; " << built.method << '\n';
    report_energy(built);
    return clough_tocher::surface_patches(built.interpolant, built.method);
  }
  if (o.mode != "height")
    throw InputError("--mode must be height or surface, not '" + o.mode + "'");
  if (o.resample > 0) {
    // The paper's Algorithms 1 and 2: interpolate the points, resample that surface on a
    // grid, build the final surface on the grid.
    const auto base =
        clough_tocher::build_height_field(points, TriangulationMethod::kDelaunay, initial);
    std::cout << "starting surface: " << base.interpolant.triangles().size()
              << " triangles, energy " << base.interpolant.energy() << '\n';
    const auto built = clough_tocher::resample(base.interpolant, o.resample, triangulation);
    std::cout << built.interpolant.sites().size() << " grid points, "
              << built.interpolant.triangles().size() << " triangles; " << built.method << '\n';
    report_energy(built);
    std::cout << "max |resampled - starting surface| on a 201 x 201 grid: "
              << clough_tocher::max_difference(base.interpolant, built.interpolant, 201) << '\n';
    return clough_tocher::height_field_patches(built.interpolant, built.method);
  }
  const auto built = clough_tocher::build_height_field(points, triangulation, initial);
  std::cout << built.interpolant.triangles().size() << " triangles; " << built.method << '\n';
  report_energy(built);
  return clough_tocher::height_field_patches(built.interpolant, built.method);
}

void print_row(const char* name, const Extreme& g0, const Extreme& g1, const Extreme& g2) {
  const auto value = [](const Extreme& e) {
    std::ostringstream s;
    if (e.applies())
      s << std::scientific << std::setprecision(2) << e.value;
    else
      s << "-";
    return s.str();
  };
  std::cout << "  " << std::left << std::setw(12) << name << std::right << std::setw(11)
            << value(g0) << std::setw(11) << value(g1) << std::setw(11) << value(g2) << '\n';
}

// The checker's maxima on a result and how well it interpolates the input mesh.
void print_continuity(const ContinuityReport& report) {
  const ContinuityMaxima& m = report.maxima;
  std::cout << "  continuity  G0 gap/D     G1 rad  G2 rel\n";
  print_row("boundaries", m.g0, m.g1, m.g2_rel);
  print_row("vertices", m.vertex_g0, m.vertex_g1, m.vertex_g2_rel);
  print_row("knot lines", m.interior_g0, m.interior_g1, m.interior_g2_rel);
  if (report.interpolation)
    std::cout << std::scientific << std::setprecision(2) << "  interpolation: distance/D "
              << report.interpolation->position_max << ", normal "
              << report.interpolation->normal_max << " rad\n"
              << std::defaultfloat;
}

// The limits the Coons methods claim (docs/measuring-smoothness.md): G1 jump in radians, and for
// g2 the relative G2 jump.
constexpr double kCoonsG1Limit = 1e-8;
constexpr double kCoonsG2Limit = 1e-6;

// A warning naming the worst boundary where the result misses those limits: a fold or a cusp the
// construction could not avoid (coarse or folded stars).
void warn_continuity(const ContinuityReport& report, bool g2) {
  const ContinuityMaxima& m = report.maxima;
  std::ostringstream text;
  text << std::setprecision(3);
  const auto between = [&](const Extreme& e) {
    const BoundaryContinuity& b = report.boundaries[static_cast<std::size_t>(e.index)];
    return " between patches " + std::to_string(b.a.patch.index()) + " and " +
           std::to_string(b.b.patch.index());
  };
  if (m.g1.applies() && m.g1.value > kCoonsG1Limit) {
    text << "G1 jump of " << m.g1.value << " rad" << between(m.g1) << " (limit " << kCoonsG1Limit
         << ")";
  } else if (g2 && m.g2_rel.applies() && m.g2_rel.value > kCoonsG2Limit) {
    text << "G2 jump of " << m.g2_rel.value << between(m.g2_rel) << " (limit " << kCoonsG2Limit
         << ")";
  } else if (m.vertex_g1.applies() && m.vertex_g1.value > kCoonsG1Limit) {
    text << "G1 spread of " << m.vertex_g1.value << " rad at a vertex (limit " << kCoonsG1Limit
         << ")";
  } else {
    return;
  }
  std::cerr << "meshspline: warning: continuity: " << text.str()
            << "; the surface folds or has a cusp there\n";
}

CoonsOptions coons_options(const BuildOptions& o) {
  if (o.tangent_length != "projection" && o.tangent_length != "chord")
    throw InputError("--tangent-length must be projection or chord, not '" + o.tangent_length +
                     "'");
  if (o.centres != "fitted" && o.centres != "paper")
    throw InputError("--centres must be fitted or paper, not '" + o.centres + "'");
  if (o.second_cross != "fair" && o.second_cross != "least-change")
    throw InputError("--second-cross must be fair or least-change, not '" + o.second_cross + "'");
  if (o.interior != "fair" && o.interior != "coons")
    throw InputError("--interior must be fair or coons, not '" + o.interior + "'");
  return {
      o.method == "g1" ? CoonsContinuity::kG1 : CoonsContinuity::kG2,
      coons_tangents(o.tangents, "--tangents"),
      o.tangent_length == "chord" ? CoonsTangentLength::kChord : CoonsTangentLength::kProjection,
      o.centres == "paper" ? CoonsCentres::kPaper : CoonsCentres::kFitted,
      normal_policy(o.normals, "--normals"),
      triangles_named(o.triangles, "--triangles"),
      o.second_cross == "fair" ? CoonsSecondCross::kFair : CoonsSecondCross::kLeastChange,
      o.interior == "fair" ? CoonsInterior::kFair : CoonsInterior::kCoons};
}

// The self-intersection test needs every patch at once: a streamed result of up to this many
// patches (0.43 GB of degree-11 patches) is held for the shape line; a larger one leaves the
// test to `check`.
constexpr std::size_t kHeldForShape = 20000;

PatchSet held_patches(const PatchSource& source) {
  PatchSet set{source.method(), {}, source.adjacency()};
  set.patches.reserve(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) set.patches.push_back(source.patch(PatchId(i)));
  return set;
}

// The mesh of a g2 / g1 build and the seconds its reading took.
struct CoonsInput {
  PolygonSoup soup;
  double read_seconds = 0;
};

CoonsInput read_coons_input(const BuildOptions& o) {
  const base::Stopwatch watch;
  CoonsInput input{read_mesh(o), 0};
  input.read_seconds = watch.seconds();
  return input;
}

// The checker's maxima on the patches and the summary of the build.
void check_coons(const BuildOptions& o, const CoonsInput& input, const PatchSource& patches,
                 const CoonsFigures& built) {
  warn_replaced_normals(o, built.replaced_normals, built.vertices.positions.size(), input.soup);
  const BuildCheck level = build_check(o.check);
  base::Stopwatch watch;
  const std::optional<ContinuityReport> report =
      level == BuildCheck::kNone ? std::nullopt
                                 : std::optional(check_continuity(patches, built.vertices.positions,
                                                                  built.vertices.normals));
  const double check = watch.seconds();
  std::cout << o.input << ": " << input.soup.faces.size() << " faces, "
            << built.vertices.positions.size() << " vertices -> " << built.quads << " quads\n"
            << patches.size() << " " << patches.method() << " Coons patches of degree ("
            << built.degree_u << ", " << built.degree_v << "), tangents " << o.tangents << ", "
            << o.tangent_length << " lengths, " << o.centres << " centres, " << o.triangles
            << " triangles" << (o.method == "g2" ? ", " + o.second_cross + " second cross" : "")
            << ", " << (o.interior == "fair" ? "faired" : "Coons") << " interiors\n";
  if (report) {
    print_continuity(*report);
    warn_continuity(*report, o.method == "g2");
  }
  std::cout << std::scientific << std::setprecision(2)
            << "  corner compatibility mismatch (largest over patch corners): "
            << built.max_corner_mismatch << "; Sec. 6.5-6.6 residual "
            << built.max_compatibility_residual << '\n'
            << std::defaultfloat;
  watch.restart();
  if (level == BuildCheck::kFull) {
    print_shape(patches.size() <= kHeldForShape
                    ? measure_shape_against_subdivision(held_patches(patches), input.soup)
                    : measure_shape_against_subdivision(patches, input.soup));
  }
  print_unchecked(level);
  const double shape = watch.seconds();
  std::cout << std::fixed << std::setprecision(3) << "  seconds: read " << input.read_seconds
            << ", quadrangulation " << built.seconds.quadrangulation << ", vertices "
            << built.seconds.vertices << ", edges " << built.seconds.edges << ", patches "
            << built.seconds.faces << ", check " << check << ", shape " << shape << '\n'
            << std::defaultfloat;
}

// Seed 000: quadrangulation (Sec. 5), then the G2 or G1 Coons construction, every patch held
// (for the formats written from a PatchSet); the summary gives the checker's maxima on the result.
PatchSet build_coons(const BuildOptions& o) {
  const CoonsOptions options = coons_options(o);
  const CoonsInput input = read_coons_input(o);
  CoonsSurface built = build_coons_surface(input.soup, options);
  check_coons(o, input, PatchSetSource(built.patches), built);
  return std::move(built.patches);
}

// The same with the patches made when asked, for .msp / .mspb: checked and written one or two
// at a time, never all held (100k degree-(11, 11) patches are 2.2 GB).
std::unique_ptr<PatchSource> build_coons_streamed(const BuildOptions& o) {
  const CoonsOptions options = coons_options(o);
  const CoonsInput input = read_coons_input(o);
  CoonsSource built = build_coons_source(input.soup, options);
  check_coons(o, input, *built.patches, built);
  return std::move(built.patches);
}

// Seed 001: the G1 biquartic patches (Sec. 3) or the bicubic Hermite variant (Sec. 4.2) on a
// quad mesh, open or closed, or a closed mesh quadrangulated as for g2/g1; the summary gives the
// checker's maxima on the result.
PatchSet build_biquartic(const BuildOptions& o) {
  const PolygonSoup soup = read_mesh(o);
  const PolyMesh mesh(soup);
  const std::vector<Eigen::Vector3d> normals = interpolated_normals(o, mesh, soup);
  BiquarticSurface built = build_biquartic_surface(
      mesh, normals, o.method == "biquartic" ? BiquarticKind::kBiquartic : BiquarticKind::kBicubic,
      triangles_named(o.triangles, "--triangles"));
  const BuildCheck level = build_check(o.check);
  std::cout << o.input << ": " << mesh.num_faces() << " faces -> " << built.patches.patches.size()
            << " " << o.method << " patches (degree (4, 4) Bezier)\n";
  if (o.method == "biquartic") std::cout << "  curve net: " << describe_net(built) << '\n';
  if (level != BuildCheck::kNone)
    print_continuity(check_continuity(built.patches, mesh.positions(), normals));
  if (level == BuildCheck::kFull)
    print_shape(measure_shape_against_subdivision(built.patches, soup));
  print_unchecked(level);
  std::cout << std::scientific << std::setprecision(2)
            << "  largest residual of the patches' G1 conditions: " << built.max_g1_residual << '\n'
            << std::defaultfloat;
  if (built.max_g1_residual > 1e-10)
    std::cerr << "meshspline: warning: the G1 conditions could not be met exactly (residual "
              << built.max_g1_residual << "); the result is not G1 everywhere\n";
  if (!built.folds.empty()) std::cerr << "meshspline: warning: " << describe_folds(built) << '\n';
  return std::move(built.patches);
}

// Seed 001 Sec. 4.1: exact IDW patches on a quad mesh. The PatchSet holds their cubic B-spline
// fits (.msp, .step, .iges); `exact` evaluates the IDW surface itself (.obj, .ply).
PatchSet build_idw(const BuildOptions& o, io::PatchEvaluator& exact) {
  if (!(o.fit_tolerance > 0 && std::isfinite(o.fit_tolerance)))
    throw InputError("--fit-tol must be a number > 0, not " + base::decimal(o.fit_tolerance));
  const PolygonSoup soup = read_mesh(o);
  const PolyMesh mesh(soup);
  const std::vector<Eigen::Vector3d> normals = interpolated_normals(o, mesh, soup);
  const double diagonal = mesh::bounding_box_diagonal(mesh.positions());
  auto built = std::make_shared<const biquartic::IdwBuild>(
      biquartic::build_idw(mesh, normals, {o.fit_tolerance * diagonal}));
  exact = [built](std::size_t p, double u, double v) {
    return biquartic::idw_surface_jet(*built, p, u, v);
  };
  const auto [fewest, most, error] = biquartic::summarize_fits(built->fits);
  const BuildCheck level = build_check(o.check);
  if (!built->folds.empty())
    std::cerr << "meshspline: warning: " << biquartic::describe_folds(*built) << '\n';
  std::cout << o.input << ": " << mesh.num_faces() << " faces -> " << built->exact.size()
            << " exact IDW patches (not polynomial; .obj/.ply sample them)\n"
            << "  B-spline fits (.msp/.step/.iges): degree (3, 3), knots graded to the corners, "
            << fewest << (fewest == most ? "" : ".." + std::to_string(most))
            << " spans per direction; largest fit error " << std::scientific << std::setprecision(2)
            << error / diagonal << " D on a dense grid (--fit-tol " << o.fit_tolerance << ")\n"
            << std::defaultfloat;
  if (level != BuildCheck::kNone) {
    std::cout << "  continuity of the fits:\n";
    print_continuity(check_continuity(built->patches, mesh.positions(), normals));
  }
  if (level == BuildCheck::kFull)
    print_shape(measure_shape_against_subdivision(built->patches, soup));
  print_unchecked(level);
  if (error > o.fit_tolerance * diagonal)
    std::cerr << "meshspline: warning: the fit error " << error / diagonal
              << " D exceeds --fit-tol at the largest fit (" << most << " spans)\n";
  return built->patches;
}

const std::vector<std::string> kMethods = {"g2", "g1", "biquartic", "bicubic", "idw", "ct"};

std::string joined(const std::vector<std::string>& words, const std::string& separator) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : separator) + word;
  return text;
}

// --method as given, or the default for the input: g2 for a mesh file, ct for points.
std::string resolved_method(const BuildOptions& o) {
  const std::string method = o.method.empty() ? (is_mesh_file(o.input) ? "g2" : "ct") : o.method;
  if (std::find(kMethods.begin(), kMethods.end(), method) == kMethods.end())
    throw InputError("--method '" + method +
                     "' is not known (available: " + joined(kMethods, ", ") + ")");
  return method;
}

// The options only some methods take: given to another method, they are refused, not ignored.
struct MethodOption {
  const char* name;
  std::vector<std::string> methods;
};

const std::vector<MethodOption> kMethodOptions = {
    {"--tangents", {"g2", "g1"}},
    {"--tangent-length", {"g2", "g1"}},
    {"--centres", {"g2", "g1"}},
    {"--second-cross", {"g2"}},
    {"--interior", {"g2", "g1"}},
    {"--triangles", {"g2", "g1", "biquartic", "bicubic"}},
    {"--triangulation", {"ct"}},
    {"--faces", {"ct"}},
    {"--mode", {"ct"}},
    {"--resample", {"ct"}},
    {"--fit-tol", {"idw"}},
    {"--normals", {"g2", "g1", "biquartic", "bicubic", "idw"}},
    {"--repair", {"g2", "g1", "biquartic", "bicubic", "idw"}},
    {"--merge-tolerance", {"g2", "g1", "biquartic", "bicubic", "idw"}},
    {"--check", {"g2", "g1", "biquartic", "bicubic", "idw"}}};

void refuse_options_of_other_methods(const CLI::App& cmd, const std::string& method) {
  for (const MethodOption& option : kMethodOptions) {
    if (cmd.count(option.name) == 0 ||
        std::find(option.methods.begin(), option.methods.end(), method) != option.methods.end())
      continue;
    throw InputError(std::string(option.name) + " is an option of --method " +
                     joined(option.methods, " and ") + " only, not of " + method);
  }
}

// o.method is resolved_method's.
void run_build(const BuildOptions& o) {
  io::require_result_path(o.output);
  base::require_output_is_not_input(o.output, o.input);
  if (o.threads < 0)
    throw InputError("--threads must be 0 (all cores) or more, not " + std::to_string(o.threads));
  build_check(o.check);  // refused before any work
  std::optional<tbb::global_control> threads;
  if (o.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(o.threads));
  io::ExportOptions options;
  options.source = o.input;
  options.tessellation.samples = o.samples;
  const bool coons = o.method == "g2" || o.method == "g1";
  if (coons && io::is_native_extension(o.output)) {
    const std::unique_ptr<PatchSource> patches = build_coons_streamed(o);
    io::write_native_result(*patches, o.output, options);
    std::cout << patches->size() << " patches written to " << o.output << '\n';
    return;
  }
  PatchSet set;
  io::PatchEvaluator exact;  // idw: the exact surface for .obj / .ply
  if (o.method == "ct") {
    set = build_clough_tocher(o);
  } else if (coons) {
    set = build_coons(o);
  } else if (o.method == "biquartic" || o.method == "bicubic") {
    set = build_biquartic(o);
  } else {  // idw
    set = build_idw(o, exact);
  }
  io::write_result(set, o.output, options, exact);
  std::cout << set.patches.size() << " patches written to " << o.output << '\n';
}

}  // namespace

void add_build_command(CLI::App& app) {
  auto options = std::make_shared<BuildOptions>();
  CLI::App* cmd = app.add_subcommand("build", "build a spline surface from points or a mesh");
  cmd->add_option("INPUT", options->input,
                  "a mesh (OBJ, OFF, PLY, STL) for g2, g1, biquartic, bicubic, idw; for ct, points "
                  "(x y z per line, '#' comments) or a mesh file's vertices")
      ->required();
  cmd->add_option("-o,--output", options->output,
                  "result file: .msp/.mspb, .step/.stp, .igs/.iges (exact cubic pieces), .obj/.ply "
                  "(tessellation)")
      ->required();
  cmd->add_option(
      "--method", options->method,
      "g2 (default for a mesh): G2 Coons patches (Shi et al. 2011, G2 B-spline interpolation to a "
      "closed mesh); g1: G1 Coons patches; "
      "biquartic: G1 biquartic patches on quads (Xue, Demkowicz and Rachowicz, surfaces with "
      "biquartic patches); bicubic: its Sec. 4.2 "
      "bicubic variant (approximately G1); idw: its Sec. 4.1 inverse distance weighting "
      "patches (exact in .obj/.ply, B-spline fits in .msp/.step/.iges); "
      "ct (default for points): C1 Clough-Tocher (Sharma and Sha 2008, fair surfaces over "
      "data-dependent triangulations)");
  cmd->add_option("--tangents", options->tangents,
                  "g2, g1: spread (default: the star's corner angles in proportion around the "
                  "normal, docs/coons.md), revolution (Shi et al. Sec. 4 Fig. 8-9) or classic "
                  "(Eq. 10)");
  cmd->add_option("--tangent-length", options->tangent_length,
                  "g2, g1: chord (default, |V_i| = edge length: fairer on coarse meshes, "
                  "docs/coons.md) or projection (Eq. 10 as printed)");
  cmd->add_option("--centres", options->centres,
                  "g2, g1: fitted (default: faces that are not quads get their central vertex on "
                  "a quadric fitted to the face, docs/coons.md) or paper (Sec. 5.1 as printed)");
  cmd->add_option("--second-cross", options->second_cross,
                  "g2: least-change (default: Sec. 6.6 as in the paper) or fair (the free parts "
                  "of the second cross-boundary derivatives at the patch corners make each Coons "
                  "patch as fair as they can; with faired interiors that changes little and "
                  "costs most of the build, docs/coons.md)");
  cmd->add_option(
      "--check", options->check,
      "g2, g1, biquartic, bicubic, idw: what build measures before it writes: full "
      "(default: the continuity figures and the shape line, which warns of spikes, "
      "folds and self-intersections), continuity (the figures only) or none; `meshspline "
      "check` measures a written result in full");
  cmd->add_option("--interior", options->interior,
                  "g2, g1: fair (default: the control points inside the bands that continuity "
                  "fixes minimize a thin-plate energy, on the patches that then bend less, "
                  "docs/coons.md) or coons (as the Coons Boolean sum of Sec. 6.7 fills them)");
  cmd->add_option("--triangles", options->triangles,
                  "g2, g1, biquartic, bicubic: paired (default: two triangles that make a "
                  "well-shaped quad become "
                  "that quad before Sec. 5.1, docs/coons.md) or split (every triangle becomes "
                  "three quads, as in the paper)");
  cmd->add_option("--normals", options->normals,
                  "g2, g1, biquartic, bicubic, idw: auto (default: the file's normal where it is "
                  "usable, less than 90 degrees from every face at the vertex; estimated "
                  "elsewhere, with a warning), file (the file's as they are; estimated only where "
                  "it gives none) or estimated (the file's ignored)");
  cmd->add_option("--triangulation", options->triangulation,
                  "ct: delaunay (Algorithm 1) or ddt (Algorithm 2)");
  cmd->add_option(
      "--faces", options->faces,
      "ct: starting triangulation (a mesh file's triangles, indices into the points of INPUT)");
  cmd->add_option("--mode", options->mode,
                  "ct: height (z = f(x, y)) or surface (x, y, z each interpolated)");
  cmd->add_option(
      "--resample", options->resample,
      "ct, height: resample the interpolant on an N x N grid first (the paper's step 2)");
  cmd->add_option("--fit-tol", options->fit_tolerance,
                  "idw: largest B-spline fit error for .msp/.step/.iges, relative to the "
                  "bounding-box diagonal D (default 1e-4)");
  cmd->add_option("--samples", options->samples,
                  ".obj/.ply output: N x N vertices per patch (default 9)");
  cmd->add_flag("--repair", options->repair,
                "meshes: repair the mesh in memory first, as `meshspline repair` does (merge "
                "coincident vertices, remove degenerate faces, orient faces, split non-manifold "
                "vertices), each repair a note on stderr");
  cmd->add_option("--merge-tolerance", options->merge_tolerance,
                  "--repair: merge distance, relative to the bounding-box diagonal (default 1e-9)");
  cmd->add_option("--threads", options->threads,
                  "threads to use (default 0: all cores); the result is the same for any number");
  cmd->callback([options, cmd] {
    BuildOptions o = *options;
    o.method = resolved_method(o);
    refuse_options_of_other_methods(*cmd, o.method);
    run_build(o);
  });
}

}  // namespace meshspline::cli
