#include "world/ode_runtime.hpp"

#include <cstdarg>
#include <cstdio>

#include <ode/ode.h>

namespace simrip {
namespace {

//! ODE's messages are warnings, printed as ODE would; but for the exact solver's "LCP internal
//! error, s <= 0", which a degenerate set of contacts (a box resting flat on a box) raises
//! many times a second and which changes nothing (ODE's FAQ: ignore it).
void PrintOdeMessage(int number, const char* message, va_list arguments) {
  if (number == d_ERR_LCP) return;
  std::fprintf(stderr, "ODE Message %d: ", number);
  std::vfprintf(stderr, message, arguments);
  std::fputc('\n', stderr);
}

}  // namespace

void EnsureOdeReady() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(PrintOdeMessage);
  });
  thread_local const bool allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  (void)allocated;
}

std::mutex& OdeRandomMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace simrip
