#pragma once
// Dropping the vertices no face uses, as PolyMesh does: the rest keep their order, so vertex k
// of the result is vertex k of the PolyMesh of the same soup.
#include "meshspline/mesh_soup.hpp"

namespace meshspline::mesh {

// The soup without its unused vertices (positions and vertex lines), faces renumbered.
PolygonSoup without_unused_vertices(PolygonSoup soup);

}  // namespace meshspline::mesh
