#include "meshspline/clough_tocher_gradients.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>
#include <utility>

#include <tbb/enumerable_thread_specific.h>

#include "clough_tocher/index_blocks.hpp"
#include "meshspline/clough_tocher_triangulation.hpp"
#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

constexpr int kNeighbours = 12;
constexpr int kQuadratic = 5, kLinear = 2;  // unknowns of each fit

// The sites adjacent to each site in a triangulation, as compressed rows.
struct Adjacency {
  std::vector<int> start;  // site i's neighbours are neighbours[start[i] .. start[i + 1])
  std::vector<int> neighbours;
};

// Each triangle lists both other corners at each corner; an interior edge so comes twice and
// is kept once.
Adjacency adjacency(std::size_t sites, const std::vector<Triangle>& triangles) {
  std::vector<int> count(sites + 1, 0);
  for (const Triangle& t : triangles)
    for (int v : t) count[static_cast<std::size_t>(v) + 1] += 2;
  for (std::size_t i = 0; i < sites; ++i) count[i + 1] += count[i];
  std::vector<int> both(static_cast<std::size_t>(count[sites]));
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      both[fill[t[k]]++] = t[(k + 1) % 3];
      both[fill[t[k]]++] = t[(k + 2) % 3];
    }
  Adjacency a;
  a.start.reserve(sites + 1);
  a.neighbours.reserve(both.size() / 2 + sites);
  std::vector<int> listed(sites, -1);  // listed[j] == i: j is already among i's neighbours
  for (std::size_t i = 0; i < sites; ++i) {
    a.start.push_back(static_cast<int>(a.neighbours.size()));
    for (int b = count[i]; b < count[i + 1]; ++b)
      if (listed[both[b]] != static_cast<int>(i))
        listed[both[b]] = static_cast<int>(i), a.neighbours.push_back(both[b]);
  }
  a.start.push_back(static_cast<int>(a.neighbours.size()));
  return a;
}

// A site met by a search, by its index in the arrays the search works on.
struct Near {
  double squared_distance;
  int site;
};

// Puts `met` among nearest[taken .. n), which stays in `nearer` order and at most
// kNeighbours long (n counts the entries).
template <class Nearer>
void offer(const Near& met, int taken, std::array<Near, kNeighbours>& nearest, int& n,
           const Nearer& nearer) {
  if (n == kNeighbours && !nearer(met, nearest[kNeighbours - 1])) return;
  int p = n == kNeighbours ? kNeighbours - 1 : n++;
  for (; p > taken && nearer(met, nearest[p - 1]); --p) nearest[p] = nearest[p - 1];
  nearest[p] = met;
}

// The k sites nearest to a site, nearest first, found by growing the set along the
// triangulation's edges (Renka's GETNP): exact on a Delaunay triangulation, where the next
// nearest site is always adjacent to one already found. Of equally near sites the one with
// the lower input index is taken, so the result does not depend on the numbering. One per
// thread: it marks the sites met.
class NearestSites {
 public:
  NearestSites(const std::vector<Eigen::Vector2d>& sites, const std::vector<int>& input_index,
               const Adjacency& adjacent)
      : sites_(sites), input_index_(input_index), adjacent_(adjacent), seen_(sites.size(), -1) {
    int degree = 0;
    for (std::size_t v = 0; v < sites.size(); ++v)
      degree = std::max(degree, adjacent_.start[v + 1] - adjacent_.start[v]);
    fresh_.resize(static_cast<std::size_t>(degree));
  }

  // The number found: k, or fewer if fewer are connected to site i. GETNP takes the nearest
  // of the sites met, then meets that one's neighbours; nearest[taken .. n) keeps only the
  // nearest k - taken of the sites met and not yet taken, in order: the others can no longer
  // be taken.
  int find(int i, std::array<Near, kNeighbours>& nearest) {
    seen_[i] = i;
    int n = 0;
    meet(i, i, 0, nearest, n);
    for (int taken = 1; taken < n && taken < kNeighbours; ++taken)
      meet(i, nearest[taken - 1].site, taken, nearest, n);
    return n;
  }

 private:
  bool nearer(const Near& a, const Near& b) const {
    return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance &&
                                                       input_index_[a.site] < input_index_[b.site]);
  }

  void meet(int i, int v, int taken, std::array<Near, kNeighbours>& nearest, int& n) {
    // The neighbours not met before, gathered without a branch per neighbour.
    int fresh = 0;
    for (int a = adjacent_.start[v]; a < adjacent_.start[v + 1]; ++a) {
      const int j = adjacent_.neighbours[a];
      fresh_[fresh] = j;
      fresh += seen_[j] != i;
      seen_[j] = i;
    }
    for (int f = 0; f < fresh; ++f) {
      const int j = fresh_[f];
      offer({(sites_[j] - sites_[i]).squaredNorm(), j}, taken, nearest, n,
            [&](const Near& a, const Near& b) { return nearer(a, b); });
    }
  }

  const std::vector<Eigen::Vector2d>& sites_;
  const std::vector<int>& input_index_;
  const Adjacency& adjacent_;
  std::vector<int> seen_;   // seen_[j] == i: site j was met while searching for site i
  std::vector<int> fresh_;  // the neighbours of the site being met that were not met before
};

// The k nearest sites from a uniform grid of square cells over the sites' bounding box, about
// two sites per cell, stored cell by cell. A search takes every site within a guessed radius
// of the site (from the cells that meet the disc), and if there are at least k of them, sorts
// them: the first k are the k nearest. Otherwise it searches again with twice the squared
// radius. The same result as NearestSites (the same squared distances, ties to the lower
// index), without a triangulation. On strongly clustered sites a disc can hold very many;
// the search then gives up (after kMostExamined sites) and leaves the site to NearestSites.
class SiteGrid {
 public:
  static constexpr int kMostExamined = 64 * kNeighbours;
  static constexpr double kEverything = std::numeric_limits<double>::infinity();
  // The next site's first squared radius: this many times the last one's k-th squared
  // distance, which holds about 1.25 k sites (measured: fastest of 1.2 .. 1.7).
  static constexpr double kAhead = 1.25;
  // The sites met by a search: squared distances and indices, apart (the ranking loop reads
  // them faster so than as pairs).
  struct Candidates {
    std::array<double, kMostExamined + 1> squared_distance;
    std::array<int, kMostExamined + 1> site;
  };

  explicit SiteGrid(const std::vector<Eigen::Vector2d>& sites) : sites_(sites) {
    Eigen::Vector2d lo = sites.front(), hi = lo;
    for (const auto& p : sites) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    // Half the extent: finite for any finite sites, where hi - lo may overflow.
    const Eigen::Vector2d half = 0.5 * hi - 0.5 * lo;
    const double n = static_cast<double>(sites.size());
    // Cells of area 2 / density; no thinner than the longer side / (2 n) on flat boxes. The
    // area 4 half.x() half.y() is not formed: it overflows for sides beyond 1e154.
    double width = 2.0 * std::max(std::sqrt(half.x()) * std::sqrt(half.y() * 2.0 / n),
                                  half.maxCoeff() / (2.0 * n));
    if (!(width > 0.0)) width = 1.0;  // all sites at one point
    width = std::min(width, std::numeric_limits<double>::max());
    origin_ = lo, inverse_width_ = 1.0 / width, width_ = width;
    margin_ = 1e-9 * width + 1e-15 * std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
    // At most n cells along a side (the width is at least the longer side / n), so at most
    // n / 2 + 2 n + 1 cells.
    most_along_ = n;
    columns_ = cells_along(half.x()), rows_ = cells_along(half.y());
    const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
    start_.assign(cells + 1, 0);
    std::vector<int> cell_of(sites.size());
    for (std::size_t i = 0; i < sites.size(); ++i) {
      cell_of[i] = cell(sites[i]);
      ++start_[static_cast<std::size_t>(cell_of[i]) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    order_.resize(sites.size());
    points_.resize(sites.size());
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const int at = fill[cell_of[i]]++;
      order_[at] = static_cast<int>(i), points_[at] = sites[i];
    }
  }

  // The sites cell by cell: neighbours in the plane mostly near in this order.
  const std::vector<int>& order() const { return order_; }

  // The squared radius that holds about k sites where the sites are spread evenly (a cell
  // holds about two).
  double typical_squared_radius() const {
    return kNeighbours * width_ * width_ / (2.0 * std::numbers::pi);
  }

  // As NearestSites::find, or -1 if the search gave up. `guess` is the squared radius to
  // search first; the k-th squared distance found is left in it.
  int find(int i, std::array<Near, kNeighbours>& nearest, double& guess,
           Candidates& candidates) const {
    const Eigen::Vector2d p = sites_[i];
    double squared_radius = guess;
    bool grown = false, shrunk = false;  // the radius only grows or only shrinks
    for (int attempt = 0; attempt < 64; ++attempt) {
      const double reach = std::sqrt(squared_radius) * (1.0 + 1e-9) + margin_;
      const int x0 = column(p.x() - reach), x1 = column(p.x() + reach);
      const int y0 = row(p.y() - reach), y1 = row(p.y() + reach);
      const bool whole = x0 == 0 && y0 == 0 && x1 == columns_ - 1 && y1 == rows_ - 1;
      int met = 0, examined = 0;
      for (int y = y0; y <= y1 && examined <= kMostExamined; ++y) {
        const int first = start_[y * columns_ + x0], last = start_[y * columns_ + x1 + 1];
        examined += last - first;
        for (int s = first; s < last && examined <= kMostExamined; ++s) {  // no branch per site
          const double d = (points_[s] - p).squaredNorm();
          candidates.squared_distance[met] = d, candidates.site[met] = order_[s];
          met += d <= squared_radius && order_[s] != i;
        }
      }
      if (examined > kMostExamined) {
        if (grown) return -1;
        shrunk = true, squared_radius /= 4.0;
      } else if (met >= kNeighbours || squared_radius == kEverything) {
        const int n = std::min(met, kNeighbours);
        sort_nearest(candidates, met, nearest, n);
        if (n == kNeighbours) guess = nearest[n - 1].squared_distance;
        return n;
      } else {
        if (shrunk) return -1;
        grown = true;
        squared_radius =
            whole ? kEverything : std::max(2.0 * squared_radius, typical_squared_radius());
      }
    }
    return -1;
  }

 private:
  int cells_along(double half_extent) const {
    const double cells = std::ceil(2.0 * (half_extent * inverse_width_));
    return cells >= 1.0 ? static_cast<int>(std::min(cells, most_along_)) : 1;
  }
  static int clamped(double c, int cells) {
    return c >= 0.0 ? (c < cells ? static_cast<int>(c) : cells - 1) : 0;  // NaN -> 0
  }
  int column(double x) const { return clamped((x - origin_.x()) * inverse_width_, columns_); }
  int row(double y) const { return clamped((y - origin_.y()) * inverse_width_, rows_); }
  int cell(const Eigen::Vector2d& p) const { return row(p.y()) * columns_ + column(p.x()); }
  // Puts the n nearest of the first `met` candidates in nearest, in order: by counting, for
  // each, the nearer ones (no branch; the usual handful), or by a partial sort.
  static void sort_nearest(const Candidates& candidates, int met,
                           std::array<Near, kNeighbours>& nearest, int n) {
    const auto& d = candidates.squared_distance;
    const auto& s = candidates.site;
    if (met > 3 * kNeighbours) {
      std::array<Near, kMostExamined + 1> all;
      for (int a = 0; a < met; ++a) all[a] = {d[a], s[a]};
      std::partial_sort(all.begin(), all.begin() + n, all.begin() + met,
                        [](const Near& a, const Near& b) { return nearer(a, b); });
      std::copy(all.begin(), all.begin() + n, nearest.begin());
      return;
    }
    for (int a = 0; a < met; ++a) {
      int rank = 0;
      for (int b = 0; b < met; ++b) {
        rank += static_cast<int>(d[b] < d[a]) |
                (static_cast<int>(d[b] == d[a]) & static_cast<int>(s[b] < s[a]));
      }
      if (rank < n) nearest[rank] = {d[a], s[a]};
    }
  }

  static bool nearer(const Near& a, const Near& b) {
    return (a.squared_distance < b.squared_distance) |
           ((a.squared_distance == b.squared_distance) & (a.site < b.site));
  }

  const std::vector<Eigen::Vector2d>& sites_;
  Eigen::Vector2d origin_;
  double width_ = 1.0, inverse_width_ = 1.0;
  double margin_ = 0.0;  // more than the rounding of a coordinate minus a radius
  double most_along_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<int> start_;               // cell c holds order_[start_[c] .. start_[c + 1])
  std::vector<int> order_;               // the sites cell by cell
  std::vector<Eigen::Vector2d> points_;  // their positions, in the same order
};

// The lower triangle of the symmetric normal matrix, row by row: (a, b), b <= a, at
// lower_index(a, b); the first rows hold the matrix of the first unknowns.
using NormalMatrix = std::array<double, kQuadratic*(kQuadratic + 1) / 2>;
using Moment = Eigen::Matrix<double, kQuadratic, 1>;
constexpr int lower_index(int a, int b) {
  return a * (a + 1) / 2 + b;
}

// The weighted least-squares fit on the first `unknowns` monomials, from the normal equations
// (the monomials are scaled to the unit disc, so they are well conditioned); returns the
// gradient, or nothing if the sites do not determine the fit (a Cholesky pivot below 1e-12
// of the largest).
template <int unknowns>
std::optional<Eigen::Vector2d> solve(const NormalMatrix& lower, const Moment& moment) {
  Eigen::Matrix<double, unknowns, unknowns> normal;
  for (int a = 0; a < unknowns; ++a)
    for (int b = 0; b <= a; ++b) normal(a, b) = normal(b, a) = lower[lower_index(a, b)];
  const Eigen::LLT<Eigen::Matrix<double, unknowns, unknowns>> llt(normal);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Eigen::Matrix<double, unknowns, 1> pivot = llt.matrixLLT().diagonal().cwiseAbs2();
  if (!(pivot.minCoeff() > 1e-12 * pivot.maxCoeff())) return std::nullopt;
  const Eigen::Matrix<double, unknowns, 1> x = llt.solve(moment.head<unknowns>());
  return Eigen::Vector2d(x[0], x[1]);
}

// f - f_i ~ g . d + d^T H d / 2 fitted to the nearest sites.
Eigen::Vector2d fitted_gradient(const std::vector<Eigen::Vector2d>& sites,
                                const std::vector<double>& values, int i,
                                const std::array<Near, kNeighbours>& nearest, int n) {
  const double radius = 1.1 * std::sqrt(nearest[n - 1].squared_distance);
  const double inverse_radius = 1.0 / radius;
  // The offsets scaled to the unit disc, value differences and weights of the sites, one
  // lane each (lanes past n have weight 0).
  using Lanes = Eigen::Array<double, kNeighbours, 1>;
  Lanes x = Lanes::Zero(), y = Lanes::Zero(), difference = Lanes::Zero(), distance = Lanes::Ones();
  for (int r = 0; r < n; ++r) {
    const int j = nearest[r].site;
    x[r] = (sites[j].x() - sites[i].x()) * inverse_radius;
    y[r] = (sites[j].y() - sites[i].y()) * inverse_radius;
    difference[r] = values[j] - values[i];
    distance[r] = nearest[r].squared_distance;
  }
  Lanes w = distance.sqrt().inverse() - inverse_radius;  // (R - r) / (R r)
  w.tail(kNeighbours - n).setZero();
  // The weighted monomials x, y, x^2 / 2, x y, y^2 / 2.
  const std::array<Lanes, kQuadratic> row = {w * x, w * y, w * (x * x / 2), w * (x * y),
                                             w * (y * y / 2)};
  NormalMatrix normal;
  Moment moment;
  const Lanes weighted_difference = w * difference;
  for (int a = 0; a < kQuadratic; ++a) {
    for (int b = 0; b <= a; ++b) normal[lower_index(a, b)] = (row[a] * row[b]).sum();
    moment[a] = (row[a] * weighted_difference).sum();
  }
  std::optional<Eigen::Vector2d> g;
  if (n >= kQuadratic) g = solve<kQuadratic>(normal, moment);
  if (!g) g = solve<kLinear>(normal, moment);
  return g ? Eigen::Vector2d(*g / radius) : Eigen::Vector2d::Zero();
}

}  // namespace

std::vector<Eigen::Vector2d> estimate_gradients(const std::vector<Eigen::Vector2d>& sites,
                                                const std::vector<double>& values,
                                                const std::vector<Triangle>& delaunay,
                                                const std::vector<int>& order) {
  for (std::size_t t = 0; t < delaunay.size(); ++t)
    for (int v : delaunay[t])
      if (v < 0 || static_cast<std::size_t>(v) >= sites.size())
        throw InputError("triangle " + std::to_string(t) + ": vertex index " + std::to_string(v) +
                         " is out of range (there are " + std::to_string(sites.size()) + " sites)");
  if (values.size() != sites.size())
    throw InputError(std::to_string(sites.size()) + " sites but " + std::to_string(values.size()) +
                     " values");
  std::vector<int> visit(order);
  if (visit.empty()) {
    visit.resize(sites.size());
    std::iota(visit.begin(), visit.end(), 0);
  }
  const auto not_a_permutation = [&] {
    return InputError("the visiting order is not a permutation of the " +
                      std::to_string(sites.size()) + " sites");
  };
  if (visit.size() != sites.size()) throw not_a_permutation();
  std::vector<int> slot(sites.size(), -1);  // slot[visit[k]] == k
  for (std::size_t k = 0; k < visit.size(); ++k) {
    if (visit[k] < 0 || static_cast<std::size_t>(visit[k]) >= sites.size() || slot[visit[k]] >= 0)
      throw not_a_permutation();
    slot[visit[k]] = static_cast<int>(k);
  }
  // The sites renumbered in visiting order, so that neighbours are near in memory too.
  std::vector<Eigen::Vector2d> ordered_sites;
  std::vector<double> ordered_values;
  ordered_sites.reserve(sites.size());
  ordered_values.reserve(sites.size());
  for (int v : visit) ordered_sites.push_back(sites[v]), ordered_values.push_back(values[v]);
  std::vector<Triangle> triangles = delaunay;
  for (Triangle& t : triangles)
    for (int& v : t) v = slot[v];
  const Adjacency adjacent = adjacency(sites.size(), triangles);
  tbb::enumerable_thread_specific<NearestSites> searches(std::cref(ordered_sites), std::cref(visit),
                                                         std::cref(adjacent));
  std::vector<Eigen::Vector2d> gradients(sites.size(), Eigen::Vector2d::Zero());
  for_each_block(visit.size(), [&](std::size_t begin, std::size_t end) {
    NearestSites& search = searches.local();
    std::array<Near, kNeighbours> nearest;
    for (int k = static_cast<int>(begin); k < static_cast<int>(end); ++k) {
      const int n = search.find(k, nearest);
      if (n >= kLinear)
        gradients[visit[k]] = fitted_gradient(ordered_sites, ordered_values, k, nearest, n);
    }
  });
  return gradients;
}

std::vector<Eigen::Vector2d> estimate_gradients(const std::vector<Eigen::Vector2d>& sites,
                                                const std::vector<double>& values) {
  if (values.size() != sites.size())
    throw InputError(std::to_string(sites.size()) + " sites but " + std::to_string(values.size()) +
                     " values");
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (!sites[i].allFinite())
      throw InputError("site " + std::to_string(i) +
                       " has a coordinate that is not a finite number");
  std::vector<Eigen::Vector2d> gradients(sites.size(), Eigen::Vector2d::Zero());
  if (sites.empty()) return gradients;
  const SiteGrid grid(sites);
  std::vector<char> given_up(sites.size(), 0);
  for_each_block(sites.size(), [&](std::size_t begin, std::size_t end) {
    std::array<Near, kNeighbours> nearest;
    SiteGrid::Candidates candidates;
    double guess = grid.typical_squared_radius();
    for (std::size_t k = begin; k < end; ++k) {
      const int i = grid.order()[k];
      guess *= SiteGrid::kAhead;
      const int n = grid.find(i, nearest, guess, candidates);
      if (n < 0)
        given_up[i] = 1;
      else if (n >= kLinear)
        gradients[i] = fitted_gradient(sites, values, i, nearest, n);
    }
  });
  if (std::find(given_up.begin(), given_up.end(), 1) == given_up.end()) return gradients;
  // The sites of crowded cells: GETNP along the edges of their Delaunay triangulation.
  std::vector<int> identity(sites.size());
  std::iota(identity.begin(), identity.end(), 0);
  const Adjacency adjacent = adjacency(sites.size(), delaunay_triangulation(sites));
  NearestSites search(sites, identity, adjacent);
  std::array<Near, kNeighbours> nearest;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (!given_up[i]) continue;
    const int n = search.find(static_cast<int>(i), nearest);
    if (n >= kLinear)
      gradients[i] = fitted_gradient(sites, values, static_cast<int>(i), nearest, n);
  }
  return gradients;
}

std::vector<Eigen::Vector3d> vertex_normals(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<Triangle>& triangles) {
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  for (const Triangle& t : triangles) {
    const Eigen::Vector3d n =
        (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).normalized();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = points[t[(k + 1) % 3]] - points[t[k]];
      const Eigen::Vector3d b = points[t[(k + 2) % 3]] - points[t[k]];
      normals[t[k]] += std::atan2(a.cross(b).norm(), a.dot(b)) * n;
    }
  }
  for (std::size_t v = 0; v < normals.size(); ++v) {
    const double length = normals[v].norm();
    if (!(length > 1e-12))
      throw InputError(
          "vertex " + std::to_string(v) +
          " has no normal: it is in no triangle, or its triangles' normals cancel out");
    normals[v] /= length;
  }
  return normals;
}

Eigen::Matrix3d tangent_projection(const Eigen::Vector3d& n) {
  return Eigen::Matrix3d::Identity() - n * n.transpose();
}

}  // namespace meshspline::clough_tocher
