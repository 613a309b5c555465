#pragma once
// Test helper: `action` must throw InputError whose message contains `fragment`.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "meshspline/error.hpp"

namespace meshspline::spline::testing {

inline void expect_input_error(const std::function<void()>& action, const std::string& fragment) {
  try {
    action();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << fragment << "'";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

}  // namespace meshspline::spline::testing
