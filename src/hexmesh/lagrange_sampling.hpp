#pragma once
// Lagrange hexahedra sampled from the transfinite maps: node (i, j, k) of element h at
// X_h((i, j, k) / order). Nodes on a shared vertex, edge or face are one node, the first
// element's sample (the maps agree there up to rounding).
#include <span>

#include "hexmesh/hex_mesh.hpp"
#include "hexmesh/lagrange_hex_mesh.hpp"
#include "hexmesh/transfinite_hex.hpp"

namespace meshspline::hexmesh {

// elements: one per hex of mesh. order >= 1.
LagrangeHexMesh sample_lagrange(const HexMesh& mesh, std::span<const TransfiniteHex> elements,
                                int order);

}  // namespace meshspline::hexmesh
