#pragma once
// A result read one patch at a time. A PatchSet holds every patch; a source may make each patch
// only when asked (the Coons method from its edge data), so results too large to hold, such as
// 100k degree-(11, 11) patches (2.2 GB), can be written and checked in bounded memory.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline {

class PatchSource {
 public:
  virtual ~PatchSource() = default;

  virtual const std::string& method() const = 0;
  virtual std::size_t size() const = 0;
  virtual const std::vector<PatchAdjacency>& adjacency() const = 0;
  // The same patch on every call; safe to call from several threads at once. The library's
  // readers call patch() and visit() inside tbb::this_task_arena::isolate, so a thread waiting
  // there starts no other patch (their bounds on patches alive per thread hold). A source may
  // wait only on oneTBB work it runs in the calling arena (algorithms, task_group run + wait) or
  // wholly inside another arena's execute(); waiting on a task it enqueues (task_arena::enqueue)
  // or leaves running in another arena, or on other threads outside oneTBB (spin, condition
  // variable), can hang.
  virtual Patch patch(PatchId id) const = 0;
  // Calls use with the patch, alive only during the call: a source that holds its patches
  // passes its own without copying. Readers that need a patch only briefly call this.
  virtual void visit(PatchId id, const std::function<void(const Patch&)>& use) const {
    use(patch(id));
  }
};

// The patches of a PatchSet, which must outlive it.
class PatchSetSource final : public PatchSource {
 public:
  explicit PatchSetSource(const PatchSet& patches) : patches_(patches) {}

  const std::string& method() const override { return patches_.method; }
  std::size_t size() const override { return patches_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return patches_.adjacency; }
  Patch patch(PatchId id) const override { return patches_.patches[id.index()]; }
  void visit(PatchId id, const std::function<void(const Patch&)>& use) const override {
    use(patches_.patches[id.index()]);
  }

 private:
  const PatchSet& patches_;
};

}  // namespace meshspline
