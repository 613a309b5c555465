#pragma once
// What the quadrangulation of the Coons and biquartic methods does with triangles (seed 000
// Sec. 5.1 makes three quads of each, around a centre of valence 3).
#include <string_view>

namespace meshspline {

enum class Triangles {
  kPaired,  // two triangles that make a well-shaped quad become that quad first (docs/coons.md)
  kSplit,   // every triangle becomes three quads, as in the paper
};

// "paired" or "split"; `option` names the setting in the InputError otherwise.
Triangles triangles_named(std::string_view name, std::string_view option);

}  // namespace meshspline
