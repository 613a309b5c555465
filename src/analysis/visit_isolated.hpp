#pragma once
#include <tbb/task_arena.h>

#include <functional>

#include "meshspline/patch_source.hpp"

namespace meshspline::analysis {

// source.visit, isolated: while the source waits for oneTBB work of its own, this thread runs only
// that work, never another patch of the reader (which would break its bound on patches per thread).
inline void visit_isolated(const PatchSource& source, PatchId id,
                           const std::function<void(const Patch&)>& use) {
  tbb::this_task_arena::isolate([&] { source.visit(id, use); });
}

}  // namespace meshspline::analysis
