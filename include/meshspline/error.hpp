#pragma once
// Errors that reach the user. Invalid input throws InputError with a message that says
// what is wrong, where (file, line, element index) and, where it helps, what to do.
#include <stdexcept>
#include <string>

namespace meshspline {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace meshspline
