#pragma once
// Whether an exact IDW patch (idw_patch.hpp) folds: its edges are G1 and its corner normals are
// the vertex normals, but near a corner sharper than about 37 degrees the blend of the two
// corner edge functions turns S_u x S_v over along some rays into the patch (docs/idw.md), and
// the edge-to-edge comparisons of the continuity checker do not see it. The check compares
// S_u x S_v with the normal the curve net asks for (the Coons blend of the four sides' IDW edge
// normals, as patch_fold.hpp does for the biquartic patch) on a grid and along rays into the
// patch from each corner at distances down to 1e-9, where the fold sits.
#include <optional>

#include "biquartic/idw_patch.hpp"
#include "biquartic/patch_fold.hpp"

namespace meshspline::biquartic {

// The worst sample where the patch folds (cosine <= 0 or S_u x S_v vanishing): an
// (n + 1) x (n + 1) grid on [0, 1]^2 and, from each corner, rays at n - 1 angles strictly
// between the two sides at distances 1e-9, 1e-6, 1e-3 and 1e-2.
std::optional<PatchFold> find_idw_fold(const IdwPatch& patch, int n = 16);

}  // namespace meshspline::biquartic
