#include "spline/moved_patches.hpp"

#include <utility>

#include "spline/surface_arithmetic.hpp"

namespace meshspline::spline {
namespace {

class MovedPatchSource final : public PatchSource {
 public:
  MovedPatchSource(std::unique_ptr<PatchSource> source, const Eigen::Vector3d& offset)
      : source_(std::move(source)), offset_(offset) {}

  const std::string& method() const override { return source_->method(); }
  std::size_t size() const override { return source_->size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return source_->adjacency(); }
  Patch patch(PatchId id) const override {
    Patch patch = source_->patch(id);
    patch.surface = moved(patch.surface, offset_);
    return patch;
  }

 private:
  std::unique_ptr<PatchSource> source_;
  Eigen::Vector3d offset_;
};

}  // namespace

void move_patches(PatchSet& patches, const Eigen::Vector3d& offset) {
  if (offset.isZero()) return;
  for (Patch& patch : patches.patches) patch.surface = moved(patch.surface, offset);
}

std::unique_ptr<PatchSource> moved_patches(std::unique_ptr<PatchSource> source,
                                           const Eigen::Vector3d& offset) {
  if (offset.isZero()) return source;
  return std::make_unique<MovedPatchSource>(std::move(source), offset);
}

}  // namespace meshspline::spline
