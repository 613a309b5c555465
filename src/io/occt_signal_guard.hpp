#pragma once
// While alive, OpenCASCADE's signal handlers (OSD::SetSignal) are installed, so that an access
// violation or bus error inside OpenCASCADE code run under OCC_CATCH_SIGNALS (which needs
// OCC_CONVERT_SIGNALS defined where it is used) becomes a Standard_Failure there instead of
// ending the process; the handlers the process had before, for every signal SetSignal takes
// over, are put back at the end. For translators that crash on some damaged files (IGES
// boundaries whose curves no longer meet). Not for code running on other threads meanwhile: the
// handlers are the process's.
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
  // The signals OSD::SetSignal sets handlers for on Linux (OSD_signal.cxx).
  static constexpr std::array<int, 8> kSignals = {SIGFPE, SIGHUP, SIGINT, SIGQUIT,
                                                  SIGILL, SIGBUS, SIGSYS, SIGSEGV};
  std::array<struct sigaction, kSignals.size()> saved_{};
};

}  // namespace meshspline::io
