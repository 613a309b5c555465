#pragma once
// Plane sections of a PatchSet: the curves where the surface meets planes X = c, Y = c or
// Z = c, computed on the patches themselves. Every polyline vertex lies on a patch with its
// coordinate equal to c up to 1e-12 of the model size; segments are split until the
// surface curve between two vertices is within `tolerance` of the chord (checked at the
// midpoint). Written as CSV and as an SVG drawing in naval-architecture convention.
#include <Eigen/Core>
#include <iosfwd>
#include <vector>

#include "meshspline/patch_set.hpp"

namespace meshspline::analysis {

struct PlaneSection {
  int axis = 0;  // 0: X = value (stations, body plan), 1: Y (buttocks, profile), 2: Z (waterlines)
  double value = 0.0;
  std::vector<std::vector<Eigen::Vector3d>> polylines;  // joined across cells and patches
};

// Each patch is searched on a grid of `cells` x `cells` parameter cells.
PlaneSection plane_section(const PatchSet& set, int axis, double value, double tolerance,
                           int cells = 16);

// One line per polyline vertex: axis,value,polyline,vertex,x,y,z (with a header line).
void write_sections_csv(std::ostream& out, const std::vector<PlaneSection>& sections);

// Three panels: body plan (X sections drawn in the Y-Z plane), profile (Y sections in X-Z),
// waterlines (Z sections in X-Y); a panel without sections is left out.
void write_sections_svg(std::ostream& out, const std::vector<PlaneSection>& sections);

}  // namespace meshspline::analysis
