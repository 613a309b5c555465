// The surface builder MESHSPLINE_FUZZ_METHOD names ("g2", "g1", "biquartic", "bicubic", "idw")
// on a small mesh decoded from the input: one of a few corpus meshes (closed and open; quads,
// triangles and n-gons; with and without file normals), its vertices moved by offsets of a
// scale the input picks (from 1e-12 to twice the mean edge), then vertices moved onto others,
// normals turned, zeroed or dropped and faces reversed as the input says, and the options
// (normals, triangles) it picks. Beyond the common oracle: a surface that is built has finite
// control points and passes through the mesh vertices (1e-9 D).
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <array>
#include <string_view>
#include <vector>

#include "biquartic/idw_build.hpp"
#include "fuzz/fuzz_support.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace {

using namespace meshspline;

const std::vector<PolygonSoup>& base_meshes() {
  static const std::vector<PolygonSoup> meshes = [] {
    const std::filesystem::path corpus = std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus";
    std::vector<PolygonSoup> m;
    for (const char* name :
         {"generated/cube.obj", "generated/cutcube.obj", "generated/torus_6x4.obj", "real/tet.obj",
          "real/catmark_toroidal_tet.obj", "real/catmark_fvar_bound0.obj",
          "real/catmark_gregory_test1.obj", "extra/uv_sphere_5.obj"})
      m.push_back(read_polygon_soup(corpus / name));
    return m;
  }();
  return meshes;
}

double mean_edge(const PolygonSoup& soup) {
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& face : soup.faces) {
    for (std::size_t i = 0; i < face.size(); ++i) {
      sum += (soup.positions[face[i].index()] - soup.positions[face[(i + 1) % face.size()].index()])
                 .norm();
      ++count;
    }
  }
  return sum / static_cast<double>(count);
}

PolygonSoup decode_mesh(FuzzedDataProvider& in) {
  const std::vector<PolygonSoup>& bases = base_meshes();
  PolygonSoup soup = bases[in.ConsumeIntegralInRange<std::size_t>(0, bases.size() - 1)];
  constexpr std::array<double, 7> kScales = {0.0, 1e-12, 1e-6, 1e-3, 0.05, 0.3, 2.0};
  const double scale = kScales[in.ConsumeIntegralInRange<std::size_t>(0, kScales.size() - 1)] *
                       mean_edge(soup) / 127.0;
  const int moved = in.ConsumeIntegralInRange<int>(0, static_cast<int>(soup.positions.size()));
  for (int i = 0; i < moved; ++i) {
    Eigen::Vector3d& p =
        soup.positions[in.ConsumeIntegralInRange<std::size_t>(0, soup.positions.size() - 1)];
    for (int k = 0; k < 3; ++k) p[k] += scale * in.ConsumeIntegral<std::int8_t>();
  }
  const auto vertex = [&] {
    return in.ConsumeIntegralInRange<std::size_t>(0, soup.positions.size() - 1);
  };
  const int edits = in.ConsumeIntegralInRange<int>(0, 4);
  for (int e = 0; e < edits; ++e) {
    switch (in.ConsumeIntegralInRange<int>(0, 4)) {
      case 0:  // a vertex onto another
        soup.positions[vertex()] = soup.positions[vertex()];
        break;
      case 1:  // a file normal turned
        if (!soup.normals.empty()) {
          Eigen::Vector3d& n =
              soup.normals[in.ConsumeIntegralInRange<std::size_t>(0, soup.normals.size() - 1)];
          n = Eigen::Vector3d(in.ConsumeIntegral<std::int8_t>(), in.ConsumeIntegral<std::int8_t>(),
                              in.ConsumeIntegral<std::int8_t>());
        }
        break;
      case 2:  // every file normal dropped, as a reader leaves corners that name none
        for (auto& corners : soup.corner_normals) {
          for (std::int32_t& n : corners) {
            if (n >= 0) ++soup.dangling_normal_corners, n = -1;
          }
        }
        if (soup.dangling_normal_corners > 0)
          soup.dangling_normal = "fuzz input: face corner 1 refers to a normal that is not defined";
        soup.normals.clear();
        break;
      case 3: {  // a face reversed
        const std::size_t f = in.ConsumeIntegralInRange<std::size_t>(0, soup.faces.size() - 1);
        std::reverse(soup.faces[f].begin(), soup.faces[f].end());
        if (!soup.corner_normals.empty())
          std::reverse(soup.corner_normals[f].begin(), soup.corner_normals[f].end());
        break;
      }
      default:  // a vertex far away
        soup.positions[vertex()] *= 1e6;
    }
  }
  return soup;
}

void expect_interpolation(const PatchSet& patches, std::span<const Eigen::Vector3d> vertices) {
  ContinuityOptions options;
  options.samples = 5;
  const ContinuityReport report = check_continuity(patches, vertices, {}, options);
  fuzz::expect(report.interpolation && report.interpolation->position_max <= 1e-9,
               "the surface misses a mesh vertex");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const PolygonSoup soup = decode_mesh(in);
  constexpr std::array<NormalPolicy, 3> kPolicies = {NormalPolicy::kAuto, NormalPolicy::kFile,
                                                     NormalPolicy::kEstimated};
  const NormalPolicy policy = kPolicies[in.ConsumeIntegralInRange<std::size_t>(0, 2)];
  const Triangles triangles = in.ConsumeBool() ? Triangles::kPaired : Triangles::kSplit;
  const std::string_view method = MESHSPLINE_FUZZ_METHOD;
  fuzz::refusals_allowed([&] {
    if (method == "g2" || method == "g1") {
      CoonsOptions options;
      options.continuity = method == "g2" ? CoonsContinuity::kG2 : CoonsContinuity::kG1;
      options.normals = policy;
      options.triangles = triangles;
      const CoonsSurface built = build_coons_surface(soup, options);
      fuzz::expect_finite(built.patches);
      expect_interpolation(built.patches, built.vertices.positions);
      return;
    }
    const PolyMesh mesh(soup);
    require_defined_normals(soup, policy);
    const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh, policy).normals;
    if (method == "idw") {
      const double diagonal = mesh::bounding_box_diagonal(mesh.positions());
      // A coarse fit: the fit's accuracy is measured elsewhere, and each input here must be fast.
      const biquartic::IdwBuild built = biquartic::build_idw(mesh, normals, {1e-2 * diagonal});
      fuzz::expect_finite(built.patches);
      expect_interpolation(built.patches, mesh.positions());
      return;
    }
    const BiquarticSurface built = build_biquartic_surface(
        mesh, normals, method == "biquartic" ? BiquarticKind::kBiquartic : BiquarticKind::kBicubic,
        triangles);
    fuzz::expect_finite(built.patches);
    expect_interpolation(built.patches, mesh.positions());
  });
  return 0;
}
