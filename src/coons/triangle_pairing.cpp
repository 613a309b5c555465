#include "coons/triangle_pairing.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "mesh/source_edges.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

// The largest difference from a right angle of the corners of the quad (in space).
double quad_skew(const PolyMesh& mesh, const std::array<VertexId, 4>& quad) {
  double skew = 0;
  for (int k = 0; k < 4; ++k) {
    const Vector3d& at = mesh.position(quad[k]);
    const Vector3d u = mesh.position(quad[(k + 1) % 4]) - at;
    const Vector3d w = mesh.position(quad[(k + 3) % 4]) - at;
    skew = std::max(skew, std::abs(std::atan2(u.cross(w).norm(), u.dot(w)) - std::numbers::pi / 2));
  }
  return skew;
}

// The quad of the two triangles on either side of h, counter-clockwise from head(h).
std::array<VertexId, 4> merged_quad(const PolyMesh& mesh, HalfedgeId h) {
  const HalfedgeId o = mesh.opposite(h);
  return {mesh.head(h), mesh.head(mesh.next(h)), mesh.tail(h), mesh.head(mesh.next(o))};
}

Vector3d triangle_normal(const PolyMesh& mesh, HalfedgeId h) {
  const Vector3d& a = mesh.position(mesh.tail(h));
  return (mesh.position(mesh.head(h)) - a).cross(mesh.position(mesh.head(mesh.next(h))) - a);
}

struct Pair {
  double skew;
  HalfedgeId h;
};

// The edges whose two triangles make a quad within the limits, best first.
std::vector<Pair> candidate_pairs(const PolyMesh& mesh, const std::set<EdgeId>& excluded) {
  std::vector<Pair> pairs;
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    if (excluded.contains(EdgeId(e))) continue;
    const HalfedgeId h = mesh.halfedge(EdgeId(e)), o = mesh.opposite(h);
    if (mesh.is_boundary(h) || mesh.is_boundary(o)) continue;
    if (mesh.degree(mesh.face(h)) != 3 || mesh.degree(mesh.face(o)) != 3) continue;
    const Vector3d nf = triangle_normal(mesh, h), ng = triangle_normal(mesh, o);
    if (!(nf.dot(ng) > std::cos(kMaxPairFold) * nf.norm() * ng.norm())) continue;
    const double skew = quad_skew(mesh, merged_quad(mesh, h));
    if (skew <= kMaxPairSkew) pairs.push_back({skew, h});
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& p, const Pair& q) { return p.skew < q.skew; });
  return pairs;
}

// Which triangle each is paired with, through the halfedge of the shared edge on its side.
class Pairing {
 public:
  explicit Pairing(const PolyMesh& mesh) : mesh_(mesh), mate_(mesh.num_faces()) {
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
      valence_.push_back(static_cast<int>(mesh.valence(VertexId(v))));
  }

  HalfedgeId mate(std::size_t f) const { return mate_[f]; }
  bool paired(std::size_t f) const { return mate_[f].valid(); }
  std::size_t across(HalfedgeId h) const { return mesh_.face(mesh_.opposite(h)).index(); }

  // Whether every vertex keeps three edges or more after the changes: -1 removes the edge of h
  // (the triangles on its sides become one quad), +1 restores it.
  bool can_change(std::initializer_list<std::pair<HalfedgeId, int>> edges) const {
    std::map<std::size_t, int> valence;
    for (const auto& [h, change] : edges) {
      for (const VertexId v : {mesh_.tail(h), mesh_.head(h)}) {
        valence.try_emplace(v.index(), valence_[v.index()]).first->second += change;
      }
    }
    return std::all_of(valence.begin(), valence.end(), [](const auto& v) { return v.second >= 3; });
  }

  void join(HalfedgeId h) { set(h, h, mesh_.opposite(h), -1); }
  void split(HalfedgeId h) { set(h, HalfedgeId(), HalfedgeId(), +1); }

 private:
  void set(HalfedgeId h, HalfedgeId own, HalfedgeId other, int change) {
    mate_[mesh_.face(h).index()] = own;
    mate_[across(h)] = other;
    valence_[mesh_.tail(h).index()] += change;
    valence_[mesh_.head(h).index()] += change;
  }

  const PolyMesh& mesh_;
  std::vector<HalfedgeId> mate_;
  std::vector<int> valence_;
};

// Greedy pairing, best first, then augmenting paths of three edges: an unpaired triangle t
// beside a pair (u, w) whose w has an unpaired neighbour z becomes (t, u) and (w, z).
Pairing paired_triangles(const PolyMesh& mesh, const std::set<EdgeId>& excluded) {
  const std::vector<Pair> pairs = candidate_pairs(mesh, excluded);
  Pairing pairing(mesh);
  for (const Pair& pair : pairs) {
    const HalfedgeId h = pair.h;
    if (!pairing.paired(mesh.face(h).index()) && !pairing.paired(pairing.across(h)) &&
        pairing.can_change({{h, -1}}))
      pairing.join(h);
  }
  std::vector<std::vector<HalfedgeId>> options(mesh.num_faces());
  for (const Pair& pair : pairs) {
    options[mesh.face(pair.h).index()].push_back(pair.h);
    options[pairing.across(pair.h)].push_back(mesh.opposite(pair.h));
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t t = 0; t < mesh.num_faces(); ++t) {
      for (std::size_t i = 0; i < options[t].size() && !pairing.paired(t); ++i) {
        const HalfedgeId tu = options[t][i];
        const std::size_t u = pairing.across(tu);
        if (!pairing.paired(u)) continue;
        const HalfedgeId uw = pairing.mate(u);
        const std::size_t w = pairing.across(uw);
        for (const HalfedgeId wz : options[w]) {
          const std::size_t z = pairing.across(wz);
          if (z == t || pairing.paired(z) || !pairing.can_change({{uw, +1}, {tu, -1}, {wz, -1}}))
            continue;
          pairing.split(uw);
          pairing.join(tu);
          pairing.join(wz);
          changed = true;
          break;
        }
      }
    }
  }
  return pairing;
}

}  // namespace

PairedMesh pair_triangles(const PolyMesh& mesh, const std::set<EdgeId>& excluded) {
  const Pairing pairing = paired_triangles(mesh, excluded);
  std::vector<std::optional<std::array<VertexId, 4>>> merged(mesh.num_faces());
  std::vector<bool> taken(mesh.num_faces(), false);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    if (!pairing.paired(f)) continue;
    taken[f] = true;
    if (f < pairing.across(pairing.mate(f))) merged[f] = merged_quad(mesh, pairing.mate(f));
  }
  PolygonSoup soup;
  soup.positions = mesh.positions();
  std::vector<FaceId> source_face;
  std::vector<EdgeId> removed_edge;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    if (merged[f]) {
      soup.faces.emplace_back(merged[f]->begin(), merged[f]->end());
      removed_edge.push_back(mesh.edge(pairing.mate(f)));
    } else if (!taken[f]) {
      std::vector<VertexId> corners;
      for (const HalfedgeId h : mesh.face_halfedges(FaceId(f))) corners.push_back(mesh.tail(h));
      soup.faces.push_back(std::move(corners));
      removed_edge.emplace_back();
    } else {
      continue;
    }
    source_face.emplace_back(f);
  }
  PairedMesh paired{PolyMesh(soup), std::move(source_face), {}, std::move(removed_edge)};
  paired.source_edge = mesh::source_edges(paired.mesh, mesh);  // every edge is an input edge
  return paired;
}

}  // namespace meshspline::coons
