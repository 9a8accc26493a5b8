#pragma once
// Ctrl-C (SIGINT) or SIGTERM during a run: the coordinator finishes the macro step it is in,
// writes a checkpoint and stops, so `floecoupler run --resume` continues from there. A second
// signal ends the process at once (the default action). Installed for the lifetime of one
// watch; the previous handlers come back when it ends.
#include <csignal>

namespace floe::coordinator {

class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  // The signal received since the watch started (SIGINT or SIGTERM), or 0.
  static int received();

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace floe::coordinator
