#include "oxfric/common/signals.hpp"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>

namespace oxfric {

namespace {
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_signal != 0) _exit(128 + sig);  // the second signal: at once (async-signal-safe)
  g_signal = sig;
  static const char msg[] =
      "\noxfric: stop requested; ending at the next output or scan point, with the state on "
      "disk. Signal again to exit at once.\n";
  const ssize_t w = write(2, msg, sizeof msg - 1);
  (void)w;
}
}  // namespace

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_signal() { return static_cast<int>(g_signal); }

void request_stop(int signal_number) { g_signal = signal_number; }

TestSignalHook::TestSignalHook(const char* kill_var, const char* signal_var) {
  if (const char* e = std::getenv(kill_var)) kill_at_ = std::atol(e);
  if (const char* e = std::getenv(signal_var)) {
    const std::string s = e;
    const auto colon = s.find(':');
    signal_at_ = std::atol(s.substr(0, colon).c_str());
    signal_no_ = colon == std::string::npos ? SIGTERM : std::atoi(s.substr(colon + 1).c_str());
  }
}

void TestSignalHook::at(long count) const {
  if (count == kill_at_) ::kill(::getpid(), SIGKILL);
  if (count == signal_at_) ::kill(::getpid(), signal_no_);
}

}  // namespace oxfric
