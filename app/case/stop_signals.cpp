// Stop requests from SIGINT / SIGTERM through a watcher thread.
#include "app/case/stop_signals.hpp"

#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <ctime>

namespace flumelab {

namespace {

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

StopSignals::StopSignals(RunControl& control) : control_(control) {
  const sigset_t set = stop_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watcher_ = std::thread([this] {
    const sigset_t waited = stop_set();
    const timespec tick{0, 200000000};  // looks at done_ five times a second
    while (!done_.load()) {
      const int number = sigtimedwait(&waited, nullptr, &tick);
      if (number == SIGINT || number == SIGTERM) {
        if (control_.stop_requested()) continue;  // a second signal while the checkpoint is written
        signal_.store(number);
        control_.request_stop();
        std::fprintf(stderr, "\nflumelab: %s received: stopping after this step and writing a checkpoint\n",
                     number == SIGINT ? "SIGINT" : "SIGTERM");
      }
    }
  });
}

StopSignals::~StopSignals() {
  done_.store(true);
  watcher_.join();
  // Signals that came after the run ended stay pending; unblocking delivers them with their
  // default action, as if the run had not been there.
  const sigset_t set = stop_set();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace flumelab
