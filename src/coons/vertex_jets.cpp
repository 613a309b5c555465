#include "coons/vertex_jets.hpp"

#include <string>

#include "meshspline/error.hpp"

namespace meshspline::coons {

VertexJets estimate_vertex_jets(const VertexStar& star, const VertexFrame& frame,
                                std::span<const SectorNeighbourTangents> sectors) {
  const int n = star.valence();
  if (static_cast<int>(frame.tangents.size()) != n || static_cast<int>(sectors.size()) != n) {
    throw InputError("vertex jets: the star has " + std::to_string(n) + " edges but " +
                     std::to_string(frame.tangents.size()) + " tangents and " +
                     std::to_string(sectors.size()) + " sectors were given");
  }
  VertexJets jets{star.position, frame.normal, frame.tangents, {}, {}};
  jets.second_derivatives.reserve(n);
  jets.twists.reserve(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d edge = star.neighbours[i] - star.position;
    jets.second_derivatives.push_back(2.0 * edge.dot(frame.normal) * frame.normal);  // Eq. 11
    const int j = (i + 1) % n;
    jets.twists.push_back(0.5 * ((sectors[i].hat_v_j - frame.tangents[j]) +
                                 (sectors[i].hat_v_i - frame.tangents[i])));  // Eq. 12
  }
  return jets;
}

}  // namespace meshspline::coons
