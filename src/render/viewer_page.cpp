#include "render/viewer_page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string_view>

#include "analysis/surface_sample.hpp"
#include "base/base64.hpp"
#include "meshspline/differential_geometry.hpp"
#include "meshspline/error.hpp"
#include "meshspline/surface_samples.hpp"
#include "render/colour_map.hpp"
#include "render/viewer_html.hpp"
#include "spline/parameter_samples.hpp"

namespace meshspline::render {
namespace {

template <class T>
std::string base64_of(const std::vector<T>& values) {
  return base::base64(
      std::string_view(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)));
}

std::string figure(double value, const char* unit) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g%s", value, unit);
  return text;
}

int samples_per_side(const ViewerInput& input, std::size_t patches) {
  if (input.samples != 0) {
    if (input.samples < 2 || input.samples > 65)
      throw InputError("viewer: samples per patch side must be 2 to 65, not " +
                       std::to_string(input.samples));
    return input.samples;
  }
  const double side = std::sqrt(static_cast<double>(kViewerSampleBudget) / patches);
  return std::clamp(static_cast<int>(side), 4, 33);
}

}  // namespace

std::vector<ViewerMark> worst_places(const PatchSet& patches, const ContinuityReport& report) {
  struct Candidate {
    double value = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
  };
  const auto boundary = [&](const Extreme& e, double JumpLocations::*at) {
    if (!e.applies()) return Candidate{};
    const BoundaryContinuity& b = report.boundaries[static_cast<std::size_t>(e.index)];
    const BSplineSurface& s = patches.patches[b.a.patch.index()].surface;
    const Eigen::Vector2d uv = analysis::side_parameter(s, b.a.side, b.at.*at);
    return Candidate{e.value, s.evaluate(uv.x(), uv.y())};
  };
  const auto vertex = [&](const Extreme& e) {
    if (!e.applies()) return Candidate{};
    return Candidate{e.value, report.vertices[static_cast<std::size_t>(e.index)].position};
  };
  const auto knot_line = [&](const Extreme& e, double JumpLocations::*at) {
    if (!e.applies()) return Candidate{};
    const KnotLineContinuity& line = report.knot_lines[static_cast<std::size_t>(e.index)];
    const BSplineSurface& s = patches.patches[line.patch.index()].surface;
    const double t = line.at.*at;
    return Candidate{e.value,
                     line.direction == 0
                         ? s.evaluate(line.knot, spline::along(t, s.v_start(), s.v_end()))
                         : s.evaluate(spline::along(t, s.u_start(), s.u_end()), line.knot)};
  };
  const ContinuityMaxima& m = report.maxima;
  const struct {
    const char* kind;
    const char* unit;
    Candidate candidates[3];
  } measures[] = {
      {"G0",
       " D",
       {boundary(m.g0, &JumpLocations::g0), vertex(m.vertex_g0),
        knot_line(m.interior_g0, &JumpLocations::g0)}},
      {"G1",
       " rad",
       {boundary(m.g1, &JumpLocations::g1), vertex(m.vertex_g1),
        knot_line(m.interior_g1, &JumpLocations::g1)}},
      {"G2",
       " (relative)",
       {boundary(m.g2_rel, &JumpLocations::g2_rel), vertex(m.vertex_g2_rel),
        knot_line(m.interior_g2_rel, &JumpLocations::g2_rel)}},
  };
  std::vector<ViewerMark> marks;
  for (const auto& measure : measures) {
    const Candidate& worst =
        *std::max_element(std::begin(measure.candidates), std::end(measure.candidates),
                          [](const Candidate& a, const Candidate& b) { return a.value < b.value; });
    if (worst.value > 0) {
      marks.push_back({measure.kind, figure(worst.value, measure.unit), worst.position});
    }
  }
  return marks;
}

std::string viewer_page(const PatchSet& patches, const ViewerInput& input) {
  const std::size_t n = patches.patches.size();
  if (n == 0) throw InputError("viewer: the result has no patches");
  const int k = samples_per_side(input, n);
  const SurfaceSamples samples = sample_grid(PatchSetSource(patches), k, 2);
  // Positions as float32 relative to the middle of the samples' box, so that a model far
  // from the origin keeps its digits; the page adds `origin` back where it prints a position.
  Eigen::Vector3d low = samples.point.front(), high = low;
  for (const Eigen::Vector3d& p : samples.point) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector3d origin = 0.5 * (low + high);
  std::vector<float> positions, normals, curvatures, domains;
  positions.reserve(3 * samples.size());
  normals.reserve(3 * samples.size());
  curvatures.reserve(2 * samples.size());
  std::vector<double> gauss, mean, k1s, k2s;
  for (std::size_t m = 0; m < samples.size(); ++m) {
    const SurfaceJet jet{samples.point[m], samples.su[m],  samples.sv[m],
                         samples.suu[m],   samples.suv[m], samples.svv[m]};
    const std::optional<PrincipalCurvatures> k12 = principal_curvatures(jet);
    const double k1 = k12 ? k12->k1 : NAN, k2 = k12 ? k12->k2 : NAN;
    for (int c = 0; c < 3; ++c) {
      positions.push_back(static_cast<float>(samples.point[m][c] - origin[c]));
      normals.push_back(static_cast<float>(samples.normal[m][c]));
    }
    curvatures.push_back(static_cast<float>(k1));  // NaN where undefined: grey in the page
    curvatures.push_back(static_cast<float>(k2));
    gauss.push_back(k1 * k2);
    mean.push_back(0.5 * (k1 + k2));
    k1s.push_back(k1);
    k2s.push_back(k2);
  }
  for (const Patch& patch : patches.patches) {
    const BSplineSurface& s = patch.surface;
    for (const double d : {s.u_start(), s.u_end(), s.v_start(), s.v_end()})
      domains.push_back(static_cast<float>(d));
  }
  nlohmann::json data;
  data["title"] = input.title;
  data["k"] = k;
  data["patches"] = n;
  data["origin"] = {origin.x(), origin.y(), origin.z()};
  data["positions"] = base64_of(positions);
  data["normals"] = base64_of(normals);
  data["curvatures"] = base64_of(curvatures);
  data["domains"] = base64_of(domains);
  const auto range = [](const std::vector<double>& values) {
    const ColourRange r = robust_range(values);
    return r.high > r.low ? nlohmann::json{r.low, r.high} : nlohmann::json{r.low - 1, r.low + 1};
  };
  data["ranges"] = {
      {"gauss", range(gauss)}, {"mean", range(mean)}, {"max", range(k1s)}, {"min", range(k2s)}};
  data["mesh"] = nullptr;
  if (input.mesh) {
    std::vector<float> points;
    std::vector<std::uint32_t> edges;
    for (std::size_t v = 0; v < input.mesh->num_vertices(); ++v)
      for (int c = 0; c < 3; ++c)
        points.push_back(static_cast<float>(input.mesh->position(VertexId(v))[c] - origin[c]));
    for (std::size_t e = 0; e < input.mesh->num_edges(); ++e) {
      const HalfedgeId h = input.mesh->halfedge(EdgeId(e));
      edges.push_back(input.mesh->tail(h).value);
      edges.push_back(input.mesh->head(h).value);
    }
    data["mesh"] = {{"positions", base64_of(points)}, {"edges", base64_of(edges)}};
  }
  data["marks"] = nlohmann::json::array();
  for (const ViewerMark& mark : input.marks) {
    data["marks"].push_back({{"kind", mark.kind},
                             {"label", mark.label},
                             {"position",
                              {mark.position.x() - origin.x(), mark.position.y() - origin.y(),
                               mark.position.z() - origin.z()}}});
  }
  std::string text = data.dump();
  // Inside a script element "</" must not appear (it could end the element).
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 2))
    text.replace(at, 2, "<\\/");
  std::string page(kViewerTemplate);
  const std::string marker = "/*MESHSPLINE_DATA*/";
  page.replace(page.find(marker), marker.size(), text);
  return page;
}

}  // namespace meshspline::render
