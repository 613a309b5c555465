#pragma once
// OpenSubdiv's catmark_pyramid without its (all zero) normals: apex (0, 0, 2) over the square
// (+-2, 0, 0), (0, +-2, 0); four triangles and the quad base. Sec. 4's normals at the base
// corners lie in the base's plane.
#include "meshspline/mesh_soup.hpp"

namespace meshspline::test {

inline PolygonSoup pyramid_soup() {
  PolygonSoup soup;
  soup.positions = {{0, 0, 2}, {0, -2, 0}, {2, 0, 0}, {0, 2, 0}, {-2, 0, 0}};
  soup.faces = {{VertexId(0), VertexId(1), VertexId(2)},
                {VertexId(0), VertexId(2), VertexId(3)},
                {VertexId(0), VertexId(3), VertexId(4)},
                {VertexId(0), VertexId(4), VertexId(1)},
                {VertexId(4), VertexId(3), VertexId(2), VertexId(1)}};
  return soup;
}

}  // namespace meshspline::test
