// The faired interiors of the g2 patches (spline/interior_fairing.hpp) on a real mesh: every
// side keeps its position and first and second cross-boundary derivatives, and the patches the
// edges stage picks bend less.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>
#include <utility>

#include "coons/coons_build.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"
#include "spline/bending_energy.hpp"
#include "spline/interior_fairing.hpp"

namespace meshspline::coons {
namespace {

// The largest change, on 33 samples of each side, of the partials that the continuity across it
// depends on: orders below `band` across the side, up to 2 along it.
double largest_side_jet_change(const BSplineSurface& a, const BSplineSurface& b, int band) {
  double largest = 0;
  for (int s = 0; s <= 32; ++s) {
    const double t = s / 32.0;
    for (const auto& [u, v, across_u] : {std::tuple(t, 0.0, false), std::tuple(t, 1.0, false),
                                         std::tuple(0.0, t, true), std::tuple(1.0, t, true)}) {
      const SurfacePartials pa = a.derivatives(u, v, 2, 2), pb = b.derivatives(u, v, 2, 2);
      for (int k = 0; k <= 2; ++k) {
        for (int l = 0; l <= 2; ++l) {
          if ((across_u ? k : l) < band) largest = std::max(largest, (pa(k, l) - pb(k, l)).norm());
        }
      }
    }
  }
  return largest;
}

// catmark_lefthanded (OpenSubdiv's test shape: long thin bevel quads, aspect up to 20), g2 and
// g1: the patches with the Coons interior and with the faired one. Every side keeps the jet its
// continuity needs; a patch is faired only where it bends less, and most are (g2: 392 of 434,
// g1: 388); on the thin quads the Coons interior pinches (docs/coons.md), and the faired patches
// bend far less in all (g2: 52600 -> 2950, g1: 5540 -> 2830).
TEST(InteriorFairing, CatmarkLefthandedKeepsItsSideJetsAndGetsFairer) {
  const PolyMesh mesh(
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/real/catmark_lefthanded.obj"));
  const QuadMesh quads = quadrangulate(mesh);
  for (const CoonsMethod method : {CoonsMethod::g2, CoonsMethod::g1}) {
    CoonsOptions coons_options, fair_options;
    coons_options.method = fair_options.method = method;
    coons_options.fair_interior = false;
    const CoonsEdgeData coons_edges = coons_edge_data(quads, coons_options);
    const CoonsEdgeData fair_edges = coons_edge_data(quads, fair_options);
    ASSERT_EQ(fair_edges.faired_interior.size(), quads.mesh.num_faces());
    double worst_jet_change = 0, coons_energy = 0, fair_energy = 0;
    int faired = 0;
    for (std::size_t f = 0; f < quads.mesh.num_faces(); ++f) {
      const BSplineSurface coons = coons_face(quads, coons_edges, FaceId(f)).patch.surface;
      const BSplineSurface fair = coons_face(quads, fair_edges, FaceId(f)).patch.surface;
      worst_jet_change =
          std::max(worst_jet_change,
                   largest_side_jet_change(coons, fair, method == CoonsMethod::g2 ? 3 : 2));
      const double before = spline::bending_energy(coons, 6),
                   after = spline::bending_energy(fair, 6);
      EXPECT_LE(after, before) << "face " << f;
      if (fair_edges.faired_interior[f]) {
        ++faired;
        EXPECT_NE(fair.control_points(), coons.control_points()) << "face " << f;
      } else {
        EXPECT_EQ(fair.control_points(), coons.control_points()) << "face " << f;
      }
      coons_energy += before;
      fair_energy += after;
    }
    // The mesh spans about 2.5.
    EXPECT_LT(worst_jet_change, 1e-9);
    EXPECT_GT(faired, quads.mesh.num_faces() / 2);
    EXPECT_LT(fair_energy, (method == CoonsMethod::g2 ? 0.1 : 0.6) * coons_energy)
        << coons_energy << " -> " << fair_energy;
  }
}

}  // namespace
}  // namespace meshspline::coons
