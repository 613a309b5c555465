#pragma once
// Numbers in messages: the shortest decimal that reads back as the same double (std::to_chars).
// std::to_string keeps six decimals, so 1 + 1e-9 would read "1.000000" and -1e-9 "-0.000000".
#include <array>
#include <charconv>
#include <string>

namespace meshspline::base {

inline std::string decimal(double value) {
  std::array<char, 32> text;
  return std::string(text.data(), std::to_chars(text.data(), text.data() + text.size(), value).ptr);
}

}  // namespace meshspline::base
