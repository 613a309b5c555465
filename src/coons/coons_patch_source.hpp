#pragma once
// The Coons patches made one at a time from the edge data (coons_face), the same patches as
// build_coons holds: about 20 us and 21.6 kB per degree-(11, 11) patch on demand, against
// 2.2 GB held for 100k quads.
#include <string>
#include <vector>

#include "coons/coons_build.hpp"
#include "coons/quad_mesh.hpp"
#include "meshspline/patch_source.hpp"

namespace meshspline::coons {

class CoonsPatchSource final : public PatchSource {
 public:
  CoonsPatchSource(QuadMesh quads, CoonsEdgeData edges);

  const std::string& method() const override { return method_; }
  std::size_t size() const override { return quads_.mesh.num_faces(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return adjacency_; }
  Patch patch(PatchId id) const override;

 private:
  QuadMesh quads_;
  CoonsEdgeData edges_;
  std::string method_;
  std::vector<PatchAdjacency> adjacency_;
};

}  // namespace meshspline::coons
