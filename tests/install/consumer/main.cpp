// consumer MESH: the G2 surface through a closed mesh, sampled on a 3 x 3 grid per patch.
#include <iostream>

#include "meshspline/coons.hpp"
#include "meshspline/error.hpp"
#include "meshspline/surface_samples.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer MESH\n";
    return 2;
  }
  try {
    const meshspline::CoonsSurface surface =
        meshspline::build_coons_surface(meshspline::read_polygon_soup(argv[1]));
    const meshspline::SurfaceSamples samples =
        meshspline::sample_grid(meshspline::PatchSetSource(surface.patches), 3, 1);
    std::cout << surface.patches.patches.size() << " patches, " << samples.size() << " samples\n";
  } catch (const meshspline::InputError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
