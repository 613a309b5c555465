#include "meshspline/plane_sections.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <ostream>
#include <sstream>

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
    if (below > value || above < value) continue;
    const Level level{s, axis, value};
    auto at = [&](int i, int j) {
      return Eigen::Vector2d(s.u_start() + (s.u_end() - s.u_start()) * i / cells,
                             s.v_start() + (s.v_end() - s.v_start()) * j / cells);
    };
    std::vector<double> g((cells + 1) * (cells + 1));
    for (int i = 0; i <= cells; ++i)
      for (int j = 0; j <= cells; ++j) g[i * (cells + 1) + j] = level.g(at(i, j));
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
        const bool s00 = gv(i, j) > 0, s10 = gv(i + 1, j) > 0, s11 = gv(i + 1, j + 1) > 0,
                   s01 = gv(i, j + 1) > 0;
        std::vector<Eigen::Vector2d> hits;
        if (s00 != s10) hits.push_back(crossing(i, j, 0));
        if (s10 != s11) hits.push_back(crossing(i + 1, j, 1));
        if (s11 != s01) hits.push_back(crossing(i, j + 1, 0));
        if (s01 != s00) hits.push_back(crossing(i, j, 1));
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
        if (hits.size() == 2) {
          segments.emplace_back(hits[0], hits[1]);
        } else if (hits.size() == 4) {  // saddle: pair by the centre's sign
          const bool centre = level.g(0.5 * (at(i, j) + at(i + 1, j + 1))) > 0;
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
    section.polylines.push_back(std::move(line));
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

void write_sections_svg(std::ostream& out, const std::vector<PlaneSection>& sections) {
  // Panel for sections of axis a: drawn in the plane of the two other axes (h, v).
  static constexpr int kPlane[3][2] = {{1, 2}, {0, 2}, {0, 1}};
  static constexpr const char* kTitle[3] = {"Body plan (X = const, drawn in Y-Z)",
                                            "Profile (Y = const, drawn in X-Z)",
                                            "Waterlines (Z = const, drawn in X-Y)"};
  const double width = 600, height = 400, margin = 30;
  int panels = 0;
  std::ostringstream body;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    bool any = false;
    for (const PlaneSection& s : sections)
      if (s.axis == axis)
        for (const auto& line : s.polylines)
          for (const auto& p : line) {
            const Eigen::Vector2d q(p[kPlane[axis][0]], p[kPlane[axis][1]]);
            lo = lo.cwiseMin(q), hi = hi.cwiseMax(q), any = true;
          }
    if (!any) continue;
    const double scale = std::min((width - 2 * margin) / std::max(hi.x() - lo.x(), 1e-300),
                                  (height - 2 * margin) / std::max(hi.y() - lo.y(), 1e-300));
    const double top = panels * height;
    body << "<g><text x=\"" << margin << "\" y=\"" << top + 18 << "\" font-size=\"14\">"
         << kTitle[axis] << "</text>\n";
    for (const PlaneSection& s : sections) {
      if (s.axis != axis) continue;
      for (const auto& line : s.polylines) {
        body << "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"1\" points=\"";
        for (const auto& p : line)
          body << margin + (p[kPlane[axis][0]] - lo.x()) * scale << ','
               << top + height - margin - (p[kPlane[axis][1]] - lo.y()) * scale << ' ';
        body << "\"><title>"
             << "XYZ"[axis] << " = " << s.value << "</title></polyline>\n";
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
