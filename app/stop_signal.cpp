#include "app/stop_signal.hpp"

#include <csignal>
#include <pthread.h>
#include <thread>

namespace simrip {
namespace {

std::atomic<bool>& Flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

}  // namespace

void InstallStopSignal() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int signal = 0;
    sigwait(&set, &signal);
    RequestStop();
  }).detach();  // watches for the whole life of the process
}

const std::atomic<bool>& StopRequested() { return Flag(); }

void WaitForStop() { Flag().wait(false); }

void RequestStop() {
  Flag() = true;
  Flag().notify_all();
}

}  // namespace simrip
