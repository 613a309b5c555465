#include "render/render.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "meshspline/differential_geometry.hpp"
#include "meshspline/error.hpp"
#include "render/bitmap_font.hpp"
#include "render/colour_map.hpp"

namespace meshspline::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Rgb kUndefined = {128, 128, 128};
constexpr Rgb kText = {0, 0, 0};

struct ModeName {
  RenderMode mode;
  const char* name;
};
constexpr ModeName kModes[] = {{RenderMode::shaded, "shaded"},
                               {RenderMode::zebra, "zebra"},
                               {RenderMode::reflection, "reflection"},
                               {RenderMode::gauss, "gauss"},
                               {RenderMode::mean, "mean"},
                               {RenderMode::max, "max"},
                               {RenderMode::min, "min"}};

Rgb background(RenderMode mode) {
  return mode == RenderMode::zebra || mode == RenderMode::reflection ? Rgb{170, 180, 195}
                                                                     : Rgb{255, 255, 255};
}

// The normal turned towards the viewer (patches of a closed surface may face either way).
std::optional<Eigen::Vector3d> facing_normal(const SurfaceJet& jet, const Camera& camera) {
  std::optional<Eigen::Vector3d> n = unit_normal(jet);
  if (n && n->dot(camera.toward) < 0) *n = -*n;
  return n;
}

double shading(const Eigen::Vector3d& n, const Camera& camera) {
  const Eigen::Vector3d light = (camera.toward + 0.5 * camera.up - 0.3 * camera.right).normalized();
  return 0.15 + 0.85 * std::abs(n.dot(light));
}

double pixel_field(const SurfaceJet& jet, const Camera& camera, const RenderOptions& o) {
  if (o.mode == RenderMode::gauss || o.mode == RenderMode::mean) {
    const std::optional<FundamentalForms> forms = fundamental_forms(jet);
    if (!forms) return kNaN;
    return o.mode == RenderMode::gauss ? gaussian_curvature(*forms) : mean_curvature(*forms);
  }
  if (o.mode == RenderMode::max || o.mode == RenderMode::min) {
    const std::optional<PrincipalCurvatures> k = principal_curvatures(jet);
    if (!k) return kNaN;
    return o.mode == RenderMode::max ? k->k1 : k->k2;
  }
  const std::optional<Eigen::Vector3d> n = facing_normal(jet, camera);
  if (!n) return kNaN;
  if (o.mode == RenderMode::shaded) return shading(*n, camera);
  if (o.mode == RenderMode::zebra) {
    return o.stripes * std::acos(std::clamp(n->dot(camera.up), -1.0, 1.0)) / std::numbers::pi;
  }
  const Eigen::Vector3d view_ray = -camera.toward;
  const Eigen::Vector3d r = view_ray - 2.0 * view_ray.dot(*n) * *n;
  return o.stripes * std::atan2(r.dot(camera.up), r.dot(camera.toward)) / std::numbers::pi;
}

Rgb stripe_colour(double phase) {
  const bool dark = static_cast<long long>(std::floor(phase)) % 2 != 0;
  return dark ? Rgb{0, 0, 0} : Rgb{255, 255, 255};
}

Rgb grey(double intensity) {
  const auto g = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(intensity, 0.0, 1.0)));
  return {static_cast<std::uint8_t>(std::lround(0.75 * g)),
          static_cast<std::uint8_t>(std::lround(0.82 * g)), g};
}

double colour_parameter(double value, const ColourRange& range) {
  if (range.high <= range.low) return 0.5;
  return (value - range.low) / (range.high - range.low);
}

std::string number_label(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

const char* field_label(RenderMode mode) {
  switch (mode) {
    case RenderMode::gauss:
      return "GAUSS K";
    case RenderMode::mean:
      return "MEAN H";
    case RenderMode::max:
      return "MAX K1";
    case RenderMode::min:
      return "MIN K2";
    default:
      return "";
  }
}

// A vertical bar from high (top) to low (bottom) with the range printed beside it and the share
// of the values it clips below it.
void draw_colour_bar(Image& image, RenderMode mode, const ColourRange& range, double clipped) {
  const int bar_width = colour_bar_width(image.width);
  const int x0 = image.width - bar_width + 8;
  const int w = std::max(8, bar_width / 6);
  const int top = image.height / 8, bottom = image.height - image.height / 8;
  const int scale = image.height >= 480 ? 2 : 1;
  draw_text(image, x0, top - (kGlyphHeight + 4) * scale, field_label(mode), kText, scale);
  for (int y = top; y <= bottom; ++y) {
    const double t = bottom > top ? static_cast<double>(bottom - y) / (bottom - top) : 0.5;
    const Rgb c = range.high > range.low ? colour_map(t) : colour_map(0.5);
    for (int x = x0; x < x0 + w; ++x) image.set(x, y, c);
  }
  const int label_x = x0 + w + 3;
  const int half = kGlyphHeight * scale / 2;
  draw_text(image, label_x, top - half, number_label(range.high), kText, scale);
  draw_text(image, label_x, bottom - half, number_label(range.low), kText, scale);
  if (range.high > range.low) {
    draw_text(image, label_x, (top + bottom) / 2 - half,
              number_label(0.5 * (range.low + range.high)), kText, scale);
  }
  char share[32];
  std::snprintf(share, sizeof share, "%.1f%% CLIPPED", 100.0 * clipped);
  draw_text(image, x0, bottom + (kGlyphHeight + 4) * scale, share, kText, scale);
}

// Black on shading and curvature maps, red on black-and-white stripes.
void draw_patch_edges(Image& image, const FragmentBuffer& fragments, RenderMode mode) {
  const bool stripes = mode == RenderMode::zebra || mode == RenderMode::reflection;
  const Rgb edge = stripes ? Rgb{220, 30, 30} : Rgb{20, 20, 20};
  for (int y = 0; y < fragments.height; ++y) {
    for (int x = 0; x < fragments.width; ++x) {
      const int p = fragments.at(x, y).patch;
      if (p < 0) continue;
      const bool right = x + 1 < fragments.width && fragments.at(x + 1, y).patch >= 0 &&
                         fragments.at(x + 1, y).patch != p;
      const bool below = y + 1 < fragments.height && fragments.at(x, y + 1).patch >= 0 &&
                         fragments.at(x, y + 1).patch != p;
      if (right || below) image.set(x, y, edge);
    }
  }
}

void check_options(const PatchSet& set, const RenderOptions& o) {
  if (set.patches.empty()) throw InputError("render: the result has no patches");
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192) {
    throw InputError("render: picture size must lie in 16..8192 pixels each way, got " +
                     std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  if (is_curvature_map(o.mode) && o.width < colour_bar_width(o.width) + 32) {
    throw InputError(
        "render: a curvature map needs a picture at least " +
        std::to_string(colour_bar_width(o.width) + 32) + " pixels wide (the colour bar takes " +
        std::to_string(colour_bar_width(o.width)) + "), got " + std::to_string(o.width));
  }
  if (o.stripes < 1 || o.stripes > 1000) {
    throw InputError("render: --stripes must lie in 1..1000, got " + std::to_string(o.stripes));
  }
  if (o.range && !(o.range->high > o.range->low)) {
    throw InputError("render: the colour range needs low < high");
  }
}

}  // namespace

RenderMode parse_render_mode(const std::string& name) {
  for (const ModeName& m : kModes) {
    if (name == m.name) return m.mode;
  }
  throw InputError("--mode: expected shaded, zebra, reflection, gauss, mean, max or min, got '" +
                   name + "'");
}

const char* mode_name(RenderMode mode) {
  for (const ModeName& m : kModes) {
    if (m.mode == mode) return m.name;
  }
  return "";
}

bool is_curvature_map(RenderMode mode) {
  return mode == RenderMode::gauss || mode == RenderMode::mean || mode == RenderMode::max ||
         mode == RenderMode::min;
}

int colour_bar_width(int width) {
  return std::max(60, width / 5);
}

Rendering render(const PatchSet& set, const RenderOptions& o) {
  check_options(set, o);
  // The box of the surface (from a 9 x 9 sampling of each patch), not of its control points.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (const Patch& p : set.patches) {
    const BSplineSurface& s = p.surface;
    for (int i = 0; i <= 8; ++i) {
      for (int j = 0; j <= 8; ++j) {
        const Eigen::Vector3d q = s.evaluate(s.u_start() + (s.u_end() - s.u_start()) * i / 8.0,
                                             s.v_start() + (s.v_end() - s.v_start()) * j / 8.0);
        low = low.cwiseMin(q);
        high = high.cwiseMax(q);
      }
    }
  }
  const bool map = is_curvature_map(o.mode);
  const int usable = map ? o.width - colour_bar_width(o.width) : o.width;
  Rendering r;
  r.camera = fit_camera(o.view, low, high, o.width, o.height, usable);
  r.fragments = rasterize(set, r.camera);
  r.field.assign(r.fragments.fragments.size(), kNaN);
  tbb::parallel_for(0, o.height, [&](int y) {
    for (int x = 0; x < o.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * o.width + x;
      const Fragment& f = r.fragments.fragments[i];
      if (f.patch < 0) continue;
      const BSplineSurface& s = set.patches[static_cast<std::size_t>(f.patch)].surface;
      r.field[i] = pixel_field(surface_jet(s, f.u, f.v), r.camera, o);
    }
  });
  r.range = map ? o.range.value_or(robust_range(r.field)) : ColourRange{};
  r.clipped = map ? clipped_share(r.field, r.range) : 0.0;
  r.image = Image(o.width, o.height, background(o.mode));
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * o.width + x;
      if (r.fragments.fragments[i].patch < 0) continue;
      const double f = r.field[i];
      Rgb c = kUndefined;
      if (std::isfinite(f)) {
        if (map)
          c = colour_map(colour_parameter(f, r.range));
        else if (o.mode == RenderMode::shaded)
          c = grey(f);
        else
          c = stripe_colour(f);
      }
      r.image.set(x, y, c);
    }
  }
  if (o.edges) draw_patch_edges(r.image, r.fragments, o.mode);
  if (map) draw_colour_bar(r.image, o.mode, r.range, r.clipped);
  return r;
}

}  // namespace meshspline::render
