#pragma once
// Where the streamed check's second pass (continuity.cpp) leaves the samples of a boundary's side
// when the first of the boundary's two patches is made, until the second is: the boundary is then
// measured from both sides' samples and its slot freed, so that no patch is made beside another.
// At most `cap` sides wait at once; past that, the patch that would wait makes its partner instead.
#include <array>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <vector>

#include "analysis/surface_sample.hpp"

namespace meshspline::analysis {

// Samples 0 .. n - 1 of one side (side_sample), in the side's own direction.
using SideJets = std::vector<SurfaceSample>;
SideJets side_jets(const BSplineSurface& surface, PatchSide side, int samples);

class BoundarySlots {
 public:
  BoundarySlots(std::size_t boundaries, std::size_t cap);

  enum class Arrival {
    kWaits,        // `mine` was moved into the slot
    kMeasure,      // the other side was waiting: `other` holds its samples and the slot is free
    kMeasured,     // the boundary is already measured (with this patch made as a partner)
    kMakePartner,  // the slots are full: the boundary is the caller's, to measure with its partner
  };
  // The samples `mine` of one side of boundary e arrive. Safe to call from several threads.
  Arrival arrive(std::size_t e, SideJets& mine, SideJets& other);
  // Whether a call of arrive(e) would return kMeasured (so that the side need not be sampled).
  bool measured(std::size_t e) const;

  std::size_t most_waiting() const { return most_waiting_; }  // sides waiting at once, at most

 private:
  enum State : unsigned char { kEmpty, kWaiting, kDone };

  std::vector<SideJets> waiting_;
  std::vector<std::atomic<unsigned char>> state_;
  std::array<std::mutex, 64> locks_;  // boundary e under locks_[e % 64]
  std::size_t cap_;
  std::atomic<std::size_t> waiting_count_ = 0;
  std::atomic<std::size_t> most_waiting_ = 0;
};

}  // namespace meshspline::analysis
