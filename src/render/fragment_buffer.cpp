#include "render/fragment_buffer.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace meshspline::render {
namespace {

constexpr int kMaxGridCells = 512;  // per direction and patch

struct GridVertex {
  Eigen::Vector3d screen;  // x, y in pixels, depth
  double u = 0.0;
  double v = 0.0;
};

struct PatchGrid {
  int cells_u = 0;
  int cells_v = 0;
  std::vector<GridVertex> vertices;  // (cells_u + 1) x (cells_v + 1), i along u
};

int spans(const std::vector<double>& knots, int degree, int count) {
  int n = 0;
  for (int i = degree; i < count; ++i) n += knots[i + 1] > knots[i] ? 1 : 0;
  return std::max(n, 1);
}

// Screen length of the longest u- and v-isoparametric line of a coarse sampling.
std::pair<double, double> screen_lengths(const BSplineSurface& s, const Camera& camera) {
  constexpr int n = 8;
  std::vector<Eigen::Vector2d> p((n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double u = s.u_start() + (s.u_end() - s.u_start()) * i / n;
      const double v = s.v_start() + (s.v_end() - s.v_start()) * j / n;
      p[i * (n + 1) + j] = camera.project(s.evaluate(u, v)).head<2>();
    }
  }
  double length_u = 0.0, length_v = 0.0;
  for (int k = 0; k <= n; ++k) {
    double along_u = 0.0, along_v = 0.0;
    for (int m = 0; m < n; ++m) {
      along_u += (p[(m + 1) * (n + 1) + k] - p[m * (n + 1) + k]).norm();
      along_v += (p[k * (n + 1) + m + 1] - p[k * (n + 1) + m]).norm();
    }
    length_u = std::max(length_u, along_u);
    length_v = std::max(length_v, along_v);
  }
  return {length_u, length_v};
}

int cell_count(double screen_length, double cell_pixels, int minimum) {
  const double wanted = std::ceil(screen_length / cell_pixels);
  return static_cast<int>(std::clamp(wanted, static_cast<double>(minimum),
                                     static_cast<double>(std::max(minimum, kMaxGridCells))));
}

PatchGrid sample_patch(const BSplineSurface& s, const Camera& camera, double cell_pixels) {
  const auto [length_u, length_v] = screen_lengths(s, camera);
  PatchGrid grid;
  grid.cells_u =
      cell_count(length_u, cell_pixels, 4 * spans(s.knots_u(), s.degree_u(), s.count_u()));
  grid.cells_v =
      cell_count(length_v, cell_pixels, 4 * spans(s.knots_v(), s.degree_v(), s.count_v()));
  grid.vertices.resize(static_cast<std::size_t>((grid.cells_u + 1) * (grid.cells_v + 1)));
  for (int i = 0; i <= grid.cells_u; ++i) {
    for (int j = 0; j <= grid.cells_v; ++j) {
      GridVertex& g = grid.vertices[static_cast<std::size_t>(i * (grid.cells_v + 1) + j)];
      g.u = i == grid.cells_u ? s.u_end()
                              : s.u_start() + (s.u_end() - s.u_start()) * i / grid.cells_u;
      g.v = j == grid.cells_v ? s.v_end()
                              : s.v_start() + (s.v_end() - s.v_start()) * j / grid.cells_v;
      g.screen = camera.project(s.evaluate(g.u, g.v));
    }
  }
  return grid;
}

double edge_function(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x, double y) {
  return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
}

// The nearest fragment of a pixel and the nearest of another patch: near a patch edge the grid
// chords of the two patches overlap, and the pixel centre may lie on either.
struct Candidates {
  Fragment nearest;
  Fragment other;
};

void offer(Candidates& c, const Fragment& f) {
  if (f.depth > c.nearest.depth) {
    if (c.nearest.patch != f.patch) c.other = c.nearest;
    c.nearest = f;
  } else if (f.patch != c.nearest.patch && f.depth > c.other.depth) {
    c.other = f;
  }
}

// Pixel centres inside the triangle (edges included) are offered the barycentric (u, v) and
// depth.
void draw_triangle(const GridVertex& a, const GridVertex& b, const GridVertex& c, int patch,
                   int width, int height, std::vector<Candidates>& pixels) {
  const double area = edge_function(a.screen, b.screen, c.screen.x(), c.screen.y());
  if (area == 0.0 || !std::isfinite(area)) return;
  const double lo_x = std::min({a.screen.x(), b.screen.x(), c.screen.x()});
  const double hi_x = std::max({a.screen.x(), b.screen.x(), c.screen.x()});
  const double lo_y = std::min({a.screen.y(), b.screen.y(), c.screen.y()});
  const double hi_y = std::max({a.screen.y(), b.screen.y(), c.screen.y()});
  // Clamped in floating point first: a vertex far off screen must not overflow the int.
  const auto column = [&](double x) { return static_cast<int>(std::clamp(x, -1.0, 1.0 * width)); };
  const auto row = [&](double y) { return static_cast<int>(std::clamp(y, -1.0, 1.0 * height)); };
  const int x0 = std::max(0, column(std::ceil(lo_x - 0.5)));
  const int x1 = std::min(width - 1, column(std::floor(hi_x - 0.5)));
  const int y0 = std::max(0, row(std::ceil(lo_y - 0.5)));
  const int y1 = std::min(height - 1, row(std::floor(hi_y - 0.5)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double wa = edge_function(b.screen, c.screen, px, py) / area;
      const double wb = edge_function(c.screen, a.screen, px, py) / area;
      const double wc = 1.0 - wa - wb;
      if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
      offer(pixels[static_cast<std::size_t>(y) * width + x],
            {patch, wa * a.u + wb * b.u + wc * c.u, wa * a.v + wb * b.v + wc * c.v,
             wa * a.screen.z() + wb * b.screen.z() + wc * c.screen.z()});
    }
  }
}

// Newton steps on (u, v) until S(u, v) projects onto the pixel centre (to 1e-9 pixel), from the
// barycentric estimate; false if the iteration leaves the patch domain or does not settle
// within a few steps.
bool hit_pixel_centre(const BSplineSurface& s, const Camera& camera, int x, int y, Fragment& f) {
  const Eigen::Vector2d centre(x + 0.5, y + 0.5);
  double u = f.u, v = f.v;
  for (int step = 0; step < 6; ++step) {
    const SurfacePartials d = s.derivatives(u, v, 1, 1);
    const Eigen::Vector3d p = camera.project(d(0, 0));
    const Eigen::Vector2d residual = p.head<2>() - centre;
    if (residual.norm() < 1e-9) {
      f.u = u, f.v = v, f.depth = p.z();
      return true;
    }
    Eigen::Matrix2d jacobian;
    jacobian << camera.right.dot(d(1, 0)), camera.right.dot(d(0, 1)), -camera.up.dot(d(1, 0)),
        -camera.up.dot(d(0, 1));
    jacobian *= camera.pixels_per_unit;
    if (std::abs(jacobian.determinant()) < 1e-300) return false;
    const Eigen::Vector2d delta = jacobian.inverse() * residual;
    u -= delta.x(), v -= delta.y();
    if (u < s.u_start() || u > s.u_end() || v < s.v_start() || v > s.v_end()) return false;
  }
  return false;
}

// The nearest candidate whose patch holds the point seen at the pixel centre; the nearest
// barycentric estimate where neither does.
Fragment resolve(const PatchSet& set, const Camera& camera, int x, int y, const Candidates& c) {
  for (Fragment f : {c.nearest, c.other}) {
    if (f.patch >= 0 &&
        hit_pixel_centre(set.patches[static_cast<std::size_t>(f.patch)].surface, camera, x, y, f)) {
      return f;
    }
  }
  return c.nearest;
}

}  // namespace

FragmentBuffer rasterize(const PatchSet& set, const Camera& camera, double cell_pixels) {
  std::vector<PatchGrid> grids(set.patches.size());
  tbb::parallel_for(std::size_t{0}, set.patches.size(), [&](std::size_t p) {
    grids[p] = sample_patch(set.patches[p].surface, camera, cell_pixels);
  });
  // Sequential in patch order: ties in depth keep the earlier patch, on any thread count.
  std::vector<Candidates> pixels(static_cast<std::size_t>(camera.width) * camera.height);
  for (std::size_t p = 0; p < grids.size(); ++p) {
    const PatchGrid& g = grids[p];
    const auto vertex = [&](int i, int j) -> const GridVertex& {
      return g.vertices[static_cast<std::size_t>(i * (g.cells_v + 1) + j)];
    };
    const int patch = static_cast<int>(p);
    for (int i = 0; i < g.cells_u; ++i) {
      for (int j = 0; j < g.cells_v; ++j) {
        draw_triangle(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), patch, camera.width,
                      camera.height, pixels);
        draw_triangle(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1), patch, camera.width,
                      camera.height, pixels);
      }
    }
  }
  FragmentBuffer buffer;
  buffer.width = camera.width;
  buffer.height = camera.height;
  buffer.fragments.resize(pixels.size());
  tbb::parallel_for(0, buffer.height, [&](int y) {
    for (int x = 0; x < buffer.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * buffer.width + x;
      buffer.fragments[i] = resolve(set, camera, x, y, pixels[i]);
    }
  });
  return buffer;
}

}  // namespace meshspline::render
