#include "world/ode_runtime.hpp"

#include <ode/ode.h>

namespace simrip {

void EnsureOdeReady() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  thread_local const bool allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  (void)allocated;
}

std::mutex& OdeRandomMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace simrip
