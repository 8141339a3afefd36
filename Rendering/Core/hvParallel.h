// Parallel loop over independent work items on a pool of std::thread workers.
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
/// The calling thread is one of the workers; the others are threads of a pool kept alive across
/// calls (a call made while another thread's call holds the pool starts threads of its own). The
/// call returns when every item is done; if an item throws, no further item starts and the first
/// exception is rethrown here. A call from inside an item runs its items on that thread, in order
/// (thread 0). The work is called once per item: items should be coarse (tiles, rows).
HVRENDERINGCORE_EXPORT void parallelFor(
  int itemCount, int threads, const std::function<void(int item, int thread)>& work);
}

#endif
