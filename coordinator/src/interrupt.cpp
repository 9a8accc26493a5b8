#include "floe/coordinator/interrupt.hpp"

namespace floe::coordinator {

namespace {
volatile std::sig_atomic_t g_received = 0;

void on_signal(int sig) { g_received = sig; }
}  // namespace

InterruptWatch::InterruptWatch() {
  g_received = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  // SA_RESETHAND: a second signal takes the default action. No SA_RESTART: a blocking wait on
  // the bus returns early (EINTR counts as "nothing yet") and the loop sees the flag.
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

InterruptWatch::~InterruptWatch() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

int InterruptWatch::received() { return g_received; }

}  // namespace floe::coordinator
