#pragma once
// Evaluation of a Clough-Tocher result read back from a file. The patches are the cubic
// pieces exactly (clough_tocher_patches.hpp), so the PatchSet alone carries the interpolant:
// no extra section is needed in the result file.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "meshspline/clough_tocher.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::clough_tocher {

class TriangleLocator;

class CloughTocherResult {
 public:
  enum class Kind { kHeightField, kSurface };
  // The kind comes from set.method (kHeightFieldMethodPrefix or kSurfaceMethodPrefix) or,
  // for a file that does not record it (STEP, IGES), from `kind`. Throws InputError if it
  // is neither, or unless every patch is a cubic triangle, three per triangle in order.
  explicit CloughTocherResult(const PatchSet& set, std::optional<Kind> kind = std::nullopt);

  bool height_field() const { return height_field_; }

  // Height field: value and gradient (f_x, f_y) at (x, y); none outside the triangulation.
  struct HeightSample {
    double value;
    Eigen::Vector2d gradient;
  };
  std::optional<HeightSample> evaluate(const Eigen::Vector2d& x) const;

  // Surface: the domain point is the point of the triangulation (the macro triangles in R^3)
  // closest to x; returns the surface point there, its unit normal, and the distance from x
  // to the domain point. Searches all triangles (linear in their number).
  struct SurfaceSample {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
    double domain_distance;
  };
  SurfaceSample evaluate(const Eigen::Vector3d& x) const;

 private:
  struct Piece {
    std::array<Eigen::Vector3d, 3> domain;  // (P4, Pk, Pk+1)
    CubicNet<Eigen::Vector3d> net;
  };
  bool height_field_ = false;
  std::vector<Piece> pieces_;
  std::vector<std::array<Eigen::Vector3d, 3>> faces_;  // macro triangles (surface)
  std::shared_ptr<const TriangleLocator> locator_;     // over the pieces (height field)
};

}  // namespace meshspline::clough_tocher
