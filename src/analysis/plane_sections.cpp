#include "meshspline/plane_sections.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <ostream>
#include <sstream>
#include <string>

namespace meshspline::analysis {
namespace {

struct Level {  // g(u, v) = S(u, v)[axis] - value on one patch
  const BSplineSurface& s;
  int axis;
  double value;
  double g(const Eigen::Vector2d& p) const { return s.evaluate(p.x(), p.y())[axis] - value; }
};

// Zero of g on the segment a -> b (g(a) and g(b) of opposite signs, or one zero), by
// bisection with a secant guess.
Eigen::Vector2d edge_crossing(const Level& level, Eigen::Vector2d a, Eigen::Vector2d b, double ga,
                              double gb, double size) {
  for (int i = 0; i < 60; ++i) {
    if (std::abs(ga) <= 1e-13 * size) return a;
    if (std::abs(gb) <= 1e-13 * size) return b;
    const double t = std::clamp(ga / (ga - gb), 0.05, 0.95);
    const Eigen::Vector2d m = a + t * (b - a);
    const double gm = level.g(m);
    if ((gm > 0) == (ga > 0))
      a = m, ga = gm;
    else
      b = m, gb = gm;
  }
  return std::abs(ga) < std::abs(gb) ? a : b;
}

// Newton steps from p onto g = 0 along the parameter gradient, kept inside [0, 1]^2.
Eigen::Vector2d onto_level(const Level& level, Eigen::Vector2d p, double size) {
  for (int i = 0; i < 20; ++i) {
    const SurfacePartials d = level.s.derivatives(p.x(), p.y(), 1, 1);
    const double g = d(0, 0)[level.axis] - level.value;
    if (std::abs(g) <= 1e-13 * size) break;
    const Eigen::Vector2d grad(d(1, 0)[level.axis], d(0, 1)[level.axis]);
    if (grad.squaredNorm() == 0.0) break;
    p = (p - g * grad / grad.squaredNorm()).cwiseMax(0.0).cwiseMin(1.0);
  }
  return p;
}

// Appends the points after a on the level curve from a to b, split until the midpoint is
// within tolerance of the chord.
void refine(const Level& level, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
            double tolerance, double size, int depth, std::vector<Eigen::Vector3d>& out) {
  const Eigen::Vector3d pa = level.s.evaluate(a.x(), a.y()), pb = level.s.evaluate(b.x(), b.y());
  if (depth < 12) {
    const Eigen::Vector2d m = onto_level(level, 0.5 * (a + b), size);
    const Eigen::Vector3d pm = level.s.evaluate(m.x(), m.y());
    if ((pm - 0.5 * (pa + pb)).norm() > tolerance && (m - a).norm() > 1e-12 &&
        (m - b).norm() > 1e-12) {
      refine(level, a, m, tolerance, size, depth + 1, out);
      refine(level, m, b, tolerance, size, depth + 1, out);
      return;
    }
  }
  out.push_back(pb);
}

using Key = std::array<long long, 3>;

}  // namespace

PlaneSection plane_section(const PatchSet& set, int axis, double value, double tolerance,
                           int cells) {
  PlaneSection section{axis, value, {}};
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Patch& p : set.patches)
    for (const auto& c : p.surface.control_points()) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  const double size = std::max((hi - lo).norm(), 1e-300);
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  for (const Patch& patch : set.patches) {
    const BSplineSurface& s = patch.surface;
    double below = 1e300, above = -1e300;  // the patch lies in its control points' hull
    for (const auto& c : s.control_points())
      below = std::min(below, c[axis]), above = std::max(above, c[axis]);
    if (below > value + 1e-12 * size || above < value - 1e-12 * size) continue;
    const Level level{s, axis, value};
    auto at = [&](int i, int j) {
      return Eigen::Vector2d(s.u_start() + (s.u_end() - s.u_start()) * i / cells,
                             s.v_start() + (s.v_end() - s.v_start()) * j / cells);
    };
    // A plane along a patch side (a triangulation edge on a grid line) meets the side's
    // grid points up to rounding: those values are snapped to 0 and, like all zeros, count
    // as positive, so that the curve is found once, from the patch on the negative side.
    std::vector<double> g((cells + 1) * (cells + 1));
    for (int i = 0; i <= cells; ++i)
      for (int j = 0; j <= cells; ++j) {
        const double v = level.g(at(i, j));
        g[i * (cells + 1) + j] = std::abs(v) <= 1e-12 * size ? 0.0 : v;
      }
    auto gv = [&](int i, int j) { return g[i * (cells + 1) + j]; };
    // Crossing on each grid edge, computed once: key (i, j, direction).
    std::map<std::array<int, 3>, Eigen::Vector2d> crossings;
    auto crossing = [&](int i, int j, int dir) {
      const auto key = std::array<int, 3>{i, j, dir};
      auto it = crossings.find(key);
      if (it != crossings.end()) return it->second;
      const int i2 = i + (dir == 0), j2 = j + (dir == 1);
      const Eigen::Vector2d c =
          edge_crossing(level, at(i, j), at(i2, j2), gv(i, j), gv(i2, j2), size);
      return crossings.emplace(key, c).first->second;
    };
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j) {
        // Corners counter-clockwise; the sign test treats g = 0 as positive.
        const bool s00 = gv(i, j) >= 0, s10 = gv(i + 1, j) >= 0, s11 = gv(i + 1, j + 1) >= 0,
                   s01 = gv(i, j + 1) >= 0;
        std::vector<Eigen::Vector2d> hits;
        if (s00 != s10) hits.push_back(crossing(i, j, 0));
        if (s10 != s11) hits.push_back(crossing(i + 1, j, 1));
        if (s11 != s01) hits.push_back(crossing(i, j + 1, 0));
        if (s01 != s00) hits.push_back(crossing(i, j, 1));
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
        if (hits.size() == 2) {
          segments.emplace_back(hits[0], hits[1]);
        } else if (hits.size() == 4) {  // saddle: pair by the centre's sign
          const bool centre = level.g(0.5 * (at(i, j) + at(i + 1, j + 1))) >= 0;
          if (centre == s00)
            segments.emplace_back(hits[0], hits[1]), segments.emplace_back(hits[2], hits[3]);
          else
            segments.emplace_back(hits[3], hits[0]), segments.emplace_back(hits[1], hits[2]);
        }
        for (const auto& [a, b] : segments) {
          std::vector<Eigen::Vector3d> piece = {s.evaluate(a.x(), a.y())};
          refine(level, a, b, tolerance, size, 0, piece);
          pieces.push_back(std::move(piece));
        }
      }
  }
  // Join pieces whose ends coincide (to 1e-9 of the model size), in input order.
  const double q = 1e-9 * size;
  auto key = [&](const Eigen::Vector3d& p) {
    return Key{std::llround(p.x() / q), std::llround(p.y() / q), std::llround(p.z() / q)};
  };
  std::multimap<Key, std::size_t> ends;  // end point -> piece
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    ends.emplace(key(pieces[k].front()), k);
    ends.emplace(key(pieces[k].back()), k);
  }
  std::vector<bool> used(pieces.size(), false);
  auto take_next = [&](const Eigen::Vector3d& p) -> std::ptrdiff_t {
    const Key k = key(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto range = ends.equal_range(Key{k[0] + dx, k[1] + dy, k[2] + dz});
          for (auto it = range.first; it != range.second; ++it)
            if (!used[it->second]) return static_cast<std::ptrdiff_t>(it->second);
        }
    return -1;
  };
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (used[k]) continue;
    used[k] = true;
    std::vector<Eigen::Vector3d> line = pieces[k];
    for (int side = 0; side < 2; ++side) {
      for (std::ptrdiff_t n; (n = take_next(line.back())) >= 0;) {
        used[static_cast<std::size_t>(n)] = true;
        std::vector<Eigen::Vector3d> next = pieces[static_cast<std::size_t>(n)];
        if ((next.back() - line.back()).norm() < (next.front() - line.back()).norm())
          std::reverse(next.begin(), next.end());
        line.insert(line.end(), next.begin() + 1, next.end());
      }
      std::reverse(line.begin(), line.end());
    }
    // Planes through data points or along patch sides repeat a point; keep one.
    line.erase(std::unique(line.begin(), line.end(),
                           [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                             return (a - b).norm() <= q;
                           }),
               line.end());
    // A patch touching the plane at one corner only gives a single point.
    if (line.size() >= 2) section.polylines.push_back(std::move(line));
  }
  return section;
}

void write_sections_csv(std::ostream& out, const std::vector<PlaneSection>& sections) {
  out.precision(17);
  out << "axis,value,polyline,vertex,x,y,z\n";
  for (const PlaneSection& s : sections)
    for (std::size_t l = 0; l < s.polylines.size(); ++l)
      for (std::size_t v = 0; v < s.polylines[l].size(); ++v) {
        const Eigen::Vector3d& p = s.polylines[l][v];
        out << "XYZ"[s.axis] << ',' << s.value << ',' << l << ',' << v << ',' << p.x() << ','
            << p.y() << ',' << p.z() << '\n';
      }
}

namespace {

// A round step (1, 2 or 5 times a power of ten) giving about `count` ticks over `range`.
double tick_step(double range, int count) {
  const double raw = std::max(range, 1e-300) / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

// The multiples of step in [lo, lo + size], counted rather than accumulated (at most ~2 count).
std::vector<double> ticks(double lo, double size, double step) {
  std::vector<double> t;
  const double first = std::ceil(lo / step);
  for (int k = 0; k < 64; ++k) {
    const double v = (first + k) * step;
    if (v > lo + size + 1e-9 * step) break;
    t.push_back(v);
  }
  return t;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << (std::abs(v) < 1e-12 ? 0.0 : v);
  return s.str();
}

}  // namespace

void write_sections_svg(std::ostream& out, const std::vector<PlaneSection>& sections) {
  // Panel for sections of axis a: drawn in the plane of the two other axes (h, v), both at
  // the same scale, +X (forward) to the right in the profile and the waterlines.
  static constexpr int kPlane[3][2] = {{1, 2}, {0, 2}, {0, 1}};
  static constexpr const char* kTitle[3] = {
      "Body plan: stations X = const (aft of the middle station mirrored to the left)",
      "Profile: buttocks Y = const", "Waterlines: Z = const"};
  static constexpr const char* kAxis[3] = {"X", "Y", "Z"};
  const double width = 800, height = 460, left = 60, right = 20, top_margin = 40, bottom = 45;
  // Body plan: stations from the middle of the stations' X range forward go right.
  double x_lo = 1e300, x_hi = -1e300;
  for (const PlaneSection& s : sections)
    if (s.axis == 0) x_lo = std::min(x_lo, s.value), x_hi = std::max(x_hi, s.value);
  const double middle = 0.5 * (x_lo + x_hi);
  auto drawn = [&](const PlaneSection& s, const Eigen::Vector3d& p) {
    const Eigen::Vector2d q(p[kPlane[s.axis][0]], p[kPlane[s.axis][1]]);
    if (s.axis != 0) return q;
    return Eigen::Vector2d((s.value >= middle ? 1.0 : -1.0) * std::abs(q.x()), q.y());
  };
  int panels = 0;
  std::ostringstream body;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    bool any = false;
    for (const PlaneSection& s : sections)
      if (s.axis == axis)
        for (const auto& line : s.polylines)
          for (const auto& p : line) {
            const Eigen::Vector2d q = drawn(s, p);
            lo = lo.cwiseMin(q), hi = hi.cwiseMax(q), any = true;
          }
    if (!any) continue;
    if (axis == 0) lo.x() = std::min(lo.x(), 0.0), hi.x() = std::max(hi.x(), 0.0);  // centreline
    // A panel of no width (a flat section far from the origin) still gets ticks that move.
    const double magnitude = std::max({1.0, lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()});
    const Eigen::Vector2d size = (hi - lo).cwiseMax(1e-9 * magnitude);
    const double scale =
        std::min((width - left - right) / size.x(), (height - top_margin - bottom) / size.y());
    const double top = panels * height;
    const double x0 = left, y0 = top + height - bottom;  // where lo is drawn
    auto px = [&](double h) { return x0 + (h - lo.x()) * scale; };
    auto py = [&](double v) { return y0 - (v - lo.y()) * scale; };
    body << "<g font-family=\"sans-serif\">\n<text x=\"" << left << "\" y=\"" << top + 18
         << "\" font-size=\"13\">" << kTitle[axis] << "</text>\n";
    // Axes with ticks at round coordinates (half-breadths are unsigned in the body plan).
    const double hx = px(lo.x() + size.x()), vy = py(lo.y() + size.y());
    body << "<polyline fill=\"none\" stroke=\"gray\" points=\"" << x0 << ',' << vy << ' ' << x0
         << ',' << y0 << ' ' << hx << ',' << y0 << "\"/>\n";
    const int h_axis = kPlane[axis][0], v_axis = kPlane[axis][1];
    const double hs = tick_step(size.x(), 8), vs = tick_step(size.y(), 6);
    for (const double t : ticks(lo.x(), size.x(), hs))
      body << "<line stroke=\"gray\" x1=\"" << px(t) << "\" y1=\"" << y0 << "\" x2=\"" << px(t)
           << "\" y2=\"" << y0 + 5 << "\"/><text font-size=\"10\" text-anchor=\"middle\" x=\""
           << px(t) << "\" y=\"" << y0 + 17 << "\">" << number_text(axis == 0 ? std::abs(t) : t)
           << "</text>\n";
    for (const double t : ticks(lo.y(), size.y(), vs))
      body << "<line stroke=\"gray\" x1=\"" << x0 - 5 << "\" y1=\"" << py(t) << "\" x2=\"" << x0
           << "\" y2=\"" << py(t) << "\"/><text font-size=\"10\" text-anchor=\"end\" x=\"" << x0 - 8
           << "\" y=\"" << py(t) + 3 << "\">" << number_text(t) << "</text>\n";
    body << "<text font-size=\"12\" text-anchor=\"middle\" x=\"" << 0.5 * (x0 + hx) << "\" y=\""
         << y0 + 34 << "\">" << kAxis[h_axis] << (axis == 0 ? " (half-breadth)" : "")
         << "</text>\n<text font-size=\"12\" x=\"" << 8 << "\" y=\"" << 0.5 * (vy + y0) << "\">"
         << kAxis[v_axis] << "</text>\n";
    if (axis == 0)
      body << "<line stroke=\"gray\" stroke-dasharray=\"6 3\" x1=\"" << px(0) << "\" y1=\"" << vy
           << "\" x2=\"" << px(0) << "\" y2=\"" << y0 << "\"/><text font-size=\"10\" x=\""
           << px(0) + 3 << "\" y=\"" << vy + 10 << "\">CL</text>\n";
    for (const PlaneSection& s : sections) {
      if (s.axis != axis) continue;
      for (std::size_t l = 0; l < s.polylines.size(); ++l) {
        body << "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"1\" points=\"";
        for (const auto& p : s.polylines[l]) {
          const Eigen::Vector2d q = drawn(s, p);
          body << px(q.x()) << ',' << py(q.y()) << ' ';
        }
        body << "\"><title>" << kAxis[axis] << " = " << s.value << "</title></polyline>\n";
        if (l == 0) {  // the plane's value at the end of its first curve
          const Eigen::Vector2d q = drawn(s, s.polylines[0].back());
          body << "<text font-size=\"9\" fill=\"#0050a0\" x=\"" << px(q.x()) + 2 << "\" y=\""
               << py(q.y()) - 2 << "\">" << number_text(s.value) << "</text>\n";
        }
      }
    }
    body << "</g>\n";
    ++panels;
  }
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
      << panels * height << "\">\n"
      << body.str() << "</svg>\n";
}

}  // namespace meshspline::analysis
