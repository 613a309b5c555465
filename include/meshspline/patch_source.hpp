#pragma once
// A result read one patch at a time. A PatchSet holds every patch; a source may make each patch
// only when asked (the Coons method from its edge data), so results too large to hold, such as
// 100k degree-(11, 11) patches (2.2 GB), can be written and checked in bounded memory.
#include <cstddef>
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
  // The same patch on every call; safe to call from several threads at once.
  virtual Patch patch(PatchId id) const = 0;
};

// The patches of a PatchSet, which must outlive it.
class PatchSetSource final : public PatchSource {
 public:
  explicit PatchSetSource(const PatchSet& patches) : patches_(patches) {}

  const std::string& method() const override { return patches_.method; }
  std::size_t size() const override { return patches_.patches.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return patches_.adjacency; }
  Patch patch(PatchId id) const override { return patches_.patches[id.index()]; }

 private:
  const PatchSet& patches_;
};

}  // namespace meshspline
