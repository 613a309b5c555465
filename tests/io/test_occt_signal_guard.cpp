// OcctSignalGuard: a fault inside its scope becomes a Standard_Failure where OCC_CATCH_SIGNALS
// stands, and the process's own handlers are back afterwards.
#ifndef OCC_CONVERT_SIGNALS  // OpenCASCADE's CMake config defines it in RelWithDebInfo builds
#define OCC_CONVERT_SIGNALS
#endif
#include "io/occt_signal_guard.hpp"

#include <gtest/gtest.h>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>

#include <csignal>

namespace meshspline::io {
namespace {

void record_interrupt(int) {
}

TEST(OcctSignalGuard, AFaultBecomesAnExceptionAndTheHandlersComeBack) {
  struct sigaction own = {};
  own.sa_handler = record_interrupt;
  struct sigaction before_int = {}, before_segv = {};
  sigaction(SIGINT, &own, &before_int);
  sigaction(SIGSEGV, nullptr, &before_segv);

  bool caught = false;
  try {
    const OcctSignalGuard guard;
    OCC_CATCH_SIGNALS
    std::raise(SIGSEGV);
  } catch (const Standard_Failure&) {
    caught = true;
  }
  EXPECT_TRUE(caught);

  struct sigaction after = {};
  sigaction(SIGINT, nullptr, &after);
  EXPECT_EQ(after.sa_handler, &record_interrupt);
  sigaction(SIGSEGV, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before_segv.sa_handler);
  sigaction(SIGINT, &before_int, nullptr);
}

}  // namespace
}  // namespace meshspline::io
