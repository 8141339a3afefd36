// Parallel loop over independent work items on std::thread workers.
#ifndef hvParallel_h
#define hvParallel_h

#include "hvRenderingCoreModule.h"

#include <functional>

namespace hv
{
/// Number of hardware threads (at least 1).
HVRENDERINGCORE_EXPORT int hardwareThreads();

/// Calls work(item, thread) for every item in [0, itemCount), items handed out dynamically
/// to `threads` workers (threads <= 0: all hardware threads). `thread` is in [0, threads).
/// The calling thread is one of the workers; the call returns when every item is done.
HVRENDERINGCORE_EXPORT void parallelFor(
  int itemCount, int threads, const std::function<void(int item, int thread)>& work);
}

#endif
