#pragma once
// The patches of a native file, encoded in parallel and written in order: the bytes of the
// plain loop over the patches for any thread count, with a few encoded patches per thread in
// memory at a time (a degree-(11, 11) patch is about 22 kB in .mspb, 54 kB in .msp).
#include <cstddef>
#include <functional>
#include <string>

#include "meshspline/patch_source.hpp"

namespace meshspline::io {

// encode(patch, i) runs on several threads at once (oneTBB), write(bytes, i) on one, for
// i = 0, 1, ... in order. When encode throws, the error of the lowest index is rethrown
// after the patches before it are written, as the plain loop would.
void write_encoded_patches(const PatchSource& patches,
                           const std::function<std::string(const Patch&, std::size_t)>& encode,
                           const std::function<void(const std::string&, std::size_t)>& write);

}  // namespace meshspline::io
