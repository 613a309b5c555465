#include "coons/coons_patch_source.hpp"

#include <utility>

namespace meshspline::coons {

CoonsPatchSource::CoonsPatchSource(QuadMesh quads, CoonsEdgeData edges)
    : quads_(std::move(quads)),
      edges_(std::move(edges)),
      method_(method_name(edges_.method)),
      adjacency_(coons_adjacency(quads_.mesh)) {
}

Patch CoonsPatchSource::patch(PatchId id) const {
  return coons_face(quads_, edges_, FaceId(id.index())).patch;
}

}  // namespace meshspline::coons
