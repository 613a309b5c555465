#pragma once
// Typed element indices, so that a vertex index cannot be passed where a face index is meant.
#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace meshspline {

template <class Tag>
struct Id {
  static constexpr std::int32_t kInvalid = -1;
  std::int32_t value = kInvalid;

  constexpr Id() = default;
  constexpr explicit Id(std::int32_t v) : value(v) {}
  constexpr explicit Id(std::size_t v) : value(static_cast<std::int32_t>(v)) {}

  constexpr bool valid() const { return value >= 0; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(value); }
  constexpr auto operator<=>(const Id&) const = default;
};

using VertexId = Id<struct VertexTag>;
using HalfedgeId = Id<struct HalfedgeTag>;
using EdgeId = Id<struct EdgeTag>;
using FaceId = Id<struct FaceTag>;
using PatchId = Id<struct PatchTag>;

}  // namespace meshspline

template <class Tag>
struct std::hash<meshspline::Id<Tag>> {
  std::size_t operator()(meshspline::Id<Tag> id) const noexcept {
    return std::hash<std::int32_t>{}(id.value);
  }
};
