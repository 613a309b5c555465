#include "io/native_patches.hpp"

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <exception>

namespace meshspline::io {

namespace {

struct EncodedPatch {
  std::size_t index = 0;
  std::string bytes;
  std::exception_ptr error;
};

}  // namespace

// Errors are carried to the writing stage and rethrown after the pipeline has drained: a filter
// that throws cancels the pipeline, which then does not destroy the patches in flight (oneTBB).
void write_encoded_patches(const PatchSource& patches,
                           const std::function<std::string(const Patch&, std::size_t)>& encode,
                           const std::function<void(const std::string&, std::size_t)>& write) {
  const std::size_t tokens = 4 * static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  std::size_t next = 0;
  std::exception_ptr first_error;  // of the lowest index
  std::atomic<bool> failed = false;
  tbb::parallel_pipeline(
      tokens, tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                                  [&](tbb::flow_control& control) -> std::size_t {
                                                    if (next == patches.size() || failed)
                                                      control.stop();
                                                    return next++;
                                                  }) &
                  tbb::make_filter<std::size_t, EncodedPatch>(
                      tbb::filter_mode::parallel,
                      [&](std::size_t i) {
                        EncodedPatch encoded{i, {}, {}};
                        try {
                          // Isolated: while the source waits for oneTBB work of its own,
                          // this thread takes no other patch (one alive per thread).
                          tbb::this_task_arena::isolate([&] {
                            patches.visit(PatchId(i), [&](const Patch& patch) {
                              encoded.bytes = encode(patch, i);
                            });
                          });
                        } catch (...) {
                          encoded.error = std::current_exception();
                        }
                        return encoded;
                      }) &
                  tbb::make_filter<EncodedPatch, void>(tbb::filter_mode::serial_in_order,
                                                       [&](const EncodedPatch& encoded) {
                                                         if (first_error) return;
                                                         try {
                                                           if (encoded.error)
                                                             std::rethrow_exception(encoded.error);
                                                           write(encoded.bytes, encoded.index);
                                                         } catch (...) {
                                                           first_error = std::current_exception();
                                                           failed = true;
                                                         }
                                                       }));
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace meshspline::io
