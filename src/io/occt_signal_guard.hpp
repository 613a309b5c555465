#pragma once
// While alive, OpenCASCADE's signal handlers (OSD::SetSignal) are installed, so that an access
// violation or bus error inside OpenCASCADE code run under OCC_CATCH_SIGNALS becomes a
// Standard_Failure there instead of ending the process; the handlers the process had before
// are put back at the end. For translators that crash on some damaged files (IGES boundaries
// whose curves no longer meet). Not for code running on other threads meanwhile: the handlers
// are the process's.
#include <OSD.hxx>

#include <array>
#include <csignal>

namespace meshspline::io {

class OcctSignalGuard {
 public:
  OcctSignalGuard() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], nullptr, &saved_[i]);
    OSD::SetSignal(OSD_SignalMode_Set, Standard_False);
  }
  ~OcctSignalGuard() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &saved_[i], nullptr);
  }
  OcctSignalGuard(const OcctSignalGuard&) = delete;
  OcctSignalGuard& operator=(const OcctSignalGuard&) = delete;

 private:
  static constexpr std::array<int, 4> kSignals = {SIGSEGV, SIGBUS, SIGFPE, SIGILL};
  std::array<struct sigaction, kSignals.size()> saved_{};
};

}  // namespace meshspline::io
