#pragma once
// Edge provenance between two meshes on the same vertices (one made from the other by flipping
// edges or merging faces).
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline::mesh {

// Per edge of `mesh`, the edge of `source` between the same two vertices, or invalid where
// `source` has none.
std::vector<EdgeId> source_edges(const PolyMesh& mesh, const PolyMesh& source);

}  // namespace meshspline::mesh
