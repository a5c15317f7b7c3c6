// SimRip — Ctrl-C and SIGTERM as a stop request the commands can poll or wait for.
#pragma once

#include <atomic>

namespace simrip {

//! Blocks SIGINT and SIGTERM in this and every later thread and hands them to one watcher
//! thread, which sets the stop flag. Call first in a command, before it starts threads.
void InstallStopSignal();

const std::atomic<bool>& StopRequested();
void WaitForStop();  //!< blocks until a signal came or RequestStop() was called
void RequestStop();

}  // namespace simrip
