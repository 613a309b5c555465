#include "analysis/boundary_slots.hpp"

#include <utility>

namespace meshspline::analysis {

SideJets side_jets(const BSplineSurface& surface, PatchSide side, int samples) {
  SideJets jets(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) jets[i] = side_sample(surface, side, i, samples);
  return jets;
}

BoundarySlots::BoundarySlots(std::size_t boundaries, std::size_t cap)
    : waiting_(boundaries), state_(boundaries), cap_(cap) {
}

BoundarySlots::Arrival BoundarySlots::arrive(std::size_t e, SideJets& mine, SideJets& other) {
  const std::lock_guard lock(locks_[e % locks_.size()]);
  switch (state_[e].load(std::memory_order_relaxed)) {
    case kDone:
      return Arrival::kMeasured;
    case kWaiting:
      other = std::move(waiting_[e]);
      waiting_[e] = SideJets();
      state_[e] = kDone;
      --waiting_count_;
      return Arrival::kMeasure;
    default:
      break;
  }
  const std::size_t now = ++waiting_count_;
  if (now > cap_) {
    --waiting_count_;
    state_[e] = kDone;
    return Arrival::kMakePartner;
  }
  std::size_t most = most_waiting_;
  while (now > most && !most_waiting_.compare_exchange_weak(most, now)) {
  }
  waiting_[e] = std::move(mine);
  state_[e] = kWaiting;
  return Arrival::kWaits;
}

bool BoundarySlots::measured(std::size_t e) const {
  return state_[e].load(std::memory_order_relaxed) == kDone;
}

}  // namespace meshspline::analysis
