// SimRip — process-wide ODE set-up, and the lock around ODE's one global random generator.
#pragma once

#include <mutex>

namespace simrip {

//! Initialises ODE once per process (its harmless LCP warnings silenced) and its per-thread
//! data once per calling thread.
void EnsureOdeReady();

//! dWorldQuickStep reorders constraints with ODE's global generator; the seed is per-world
//! state, so "set seed, step, read seed" must not interleave between threads.
std::mutex& OdeRandomMutex();

}  // namespace simrip
