#pragma once
// SIGINT and SIGTERM as a request to stop: the first one sets a flag that a long run polls at
// its step/output boundaries (it then writes a checkpoint, the series so far and a summary
// with status: interrupted, and ends with exit status 128 + signal); a second one ends the
// process at once (exit status 128 + signal). Output files are always written to a temporary
// file and renamed, so an immediate exit leaves whole files only.
#include <stdexcept>
#include <string>

namespace oxfric {

// Installs the handlers (idempotent).
void install_stop_signals();
// 0, or the number of the first stop signal received.
int stop_signal();
// For tests and the run's own hooks: as if the signal had been received.
void request_stop(int signal_number);

// Testing aids: with the environment variable KILL_VAR=N, at(N) sends SIGKILL to this
// process; with SIGNAL_VAR=N:SIG (SIG defaults to SIGTERM), at(N) sends signal SIG (through the
// real handler). A run calls at() after each unit of work (an integration step, a scan point),
// so a test places a kill or a signal exactly, without timing.
class TestSignalHook {
 public:
  TestSignalHook(const char* kill_var, const char* signal_var);
  void at(long count) const;

 private:
  long kill_at_ = -1, signal_at_ = -1;
  int signal_no_ = 0;
};

// Thrown by a run that stopped on a signal after writing its state; main() maps it to
// exit status 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal_number, const std::string& what)
      : std::runtime_error(what), signal_(signal_number) {}
  int signal_number() const { return signal_; }
  int exit_status() const { return 128 + signal_; }

 private:
  int signal_;
};

}  // namespace oxfric
