// The shape report as text and JSON (shape.hpp).
#include <algorithm>
#include <iomanip>
#include <sstream>

#include "analysis/continuity_json.hpp"
#include "meshspline/shape.hpp"

namespace meshspline {
namespace {

using Json = nlohmann::ordered_json;

template <class T>
Json optional_json(const std::optional<T>& value) {
  return value ? Json(*value) : Json(nullptr);
}

// A figure that needs at least one patch.
Json patch_json(const ShapeReport& report, double value) {
  return report.patches > 0 ? Json(value) : Json(nullptr);
}

void put(std::ostream& out, const std::optional<double>& value, const char* unit) {
  if (value)
    out << *value << unit;
  else
    out << "n/a";
}

}  // namespace

std::string shape_summary(const ShapeReport& r) {
  std::ostringstream s;
  s << std::setprecision(3) << "shape: dev/h max " << r.dev_max;
  if (r.dev_worst.valid()) s << " (patch " << r.dev_worst.value << ")";
  s << ", p99 " << r.dev_p99 << "; hausdorff/D ";
  put(s, r.hausdorff_rel, "");
  s << "; kh p50 " << r.kh.p50 << " p90 " << r.kh.p90 << " p99 " << r.kh.p99 << " max " << r.kh.max;
  if (r.kh_worst.valid()) s << " (patch " << r.kh_worst.value << ")";
  s << "; thin-plate energy " << r.thin_plate_energy;
  if (r.singular_samples > 0) s << "; " << r.singular_samples << " singular samples";
  if (r.kh_p99_vs_subdivision || r.energy_vs_subdivision) {
    s << "; vs subdivision: kh p99 ";
    put(s, r.kh_p99_vs_subdivision, "x");
    s << ", energy ";
    put(s, r.energy_vs_subdivision, "x");
  }
  if (r.self_intersections) s << "; self-intersections " << r.self_intersections->pairs.size();
  return s.str();
}

std::optional<std::string> shape_warning(const ShapeReport& r) {
  std::ostringstream s;
  s << std::setprecision(3);
  if (r.dev_max > kShapeDevLimit) {
    s << "patch " << r.dev_worst.value << " strays " << r.dev_max
      << " face sizes from its input face (limit " << kShapeDevLimit << ")";
  }
  if (r.kh.p99 > kShapeKhP99Limit) {
    s << (s.tellp() > 0 ? "; " : "") << "p99 of kh is " << r.kh.p99 << " (limit "
      << kShapeKhP99Limit << "), largest " << r.kh.max << " at patch " << r.kh_worst.value;
  }
  if (r.self_intersections && !r.self_intersections->pairs.empty()) {
    const std::vector<PatchIntersection>& pairs = r.self_intersections->pairs;
    const PatchIntersection& widest = *std::max_element(
        pairs.begin(), pairs.end(), [](const PatchIntersection& x, const PatchIntersection& y) {
          return x.triangle_pairs < y.triangle_pairs;
        });
    s << (s.tellp() > 0 ? "; " : "") << pairs.size() << " pairs of patches intersect, widest ";
    if (widest.a == widest.b) {
      s << "patch " << widest.a.value << " with itself";
    } else {
      s << "patches " << widest.a.value << " and " << widest.b.value;
    }
    s << " near (" << widest.point.x() << ", " << widest.point.y() << ", " << widest.point.z()
      << ")";
  }
  if (s.tellp() == 0) return std::nullopt;
  return "shape: " + s.str();
}

std::string to_json(const ContinuityReport& continuity, const ShapeReport& r) {
  Json json = analysis::continuity_json(continuity);
  const bool sampled = r.kh_worst.valid();
  json["shape_dev_max"] = patch_json(r, r.dev_max);
  json["shape_dev_p99"] = patch_json(r, r.dev_p99);
  json["shape_dev_worst_patch"] = r.dev_worst.valid() ? Json(r.dev_worst.value) : Json(nullptr);
  json["shape_hausdorff_rel"] = optional_json(r.hausdorff_rel);
  json["shape_kh_p50"] = sampled ? Json(r.kh.p50) : Json(nullptr);
  json["shape_kh_p90"] = sampled ? Json(r.kh.p90) : Json(nullptr);
  json["shape_kh_p99"] = sampled ? Json(r.kh.p99) : Json(nullptr);
  json["shape_kh_max"] = sampled ? Json(r.kh.max) : Json(nullptr);
  json["shape_kh_worst_patch"] = sampled ? Json(r.kh_worst.value) : Json(nullptr);
  json["shape_singular_samples"] = r.singular_samples;
  json["shape_thin_plate_energy"] = patch_json(r, r.thin_plate_energy);
  json["shape_self_intersections"] =
      r.self_intersections ? Json(r.self_intersections->pairs.size()) : Json(nullptr);
  json["shape_kh_p99_vs_subdivision"] = optional_json(r.kh_p99_vs_subdivision);
  json["shape_energy_vs_subdivision"] = optional_json(r.energy_vs_subdivision);
  return json.dump(2) + "\n";
}

}  // namespace meshspline
