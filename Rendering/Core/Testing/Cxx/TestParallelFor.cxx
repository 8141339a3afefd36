// parallelFor on its thread pool: every item once, thread indices in range, the pool reused and
// grown across calls, calls from inside an item and from two threads at once, exceptions.
#include "hvParallel.h"
#include "hvTestCheck.h"

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace
{
/// One call: each item must run exactly once, on a thread index in [0, threads).
int checkOnce(int items, int threads)
{
  int failures = 0;
  std::vector<std::atomic<int>> runs(items);
  std::atomic<int> badThread{ 0 };
  const int expected = threads > 0 ? threads : hv::hardwareThreads();
  hv::parallelFor(items, threads,
    [&](int item, int thread)
    {
      runs[item]++;
      if (thread < 0 || thread >= expected)
      {
        badThread++;
      }
    });
  for (int i = 0; i < items; ++i)
  {
    HV_CHECK(runs[i] == 1);
  }
  HV_CHECK(badThread == 0);
  return failures;
}
}

int TestParallelFor(int, char*[])
{
  int failures = 0;
  // Many calls, thread counts up and down (the pool grows to 8 and serves fewer).
  for (int round = 0; round < 200; ++round)
  {
    failures += checkOnce(1 + round % 37, 1 + round % 8);
  }
  failures += checkOnce(1000, 0);
  failures += checkOnce(0, 4);

  // A call from inside an item runs on that thread.
  std::atomic<int> inner{ 0 };
  std::atomic<int> wrongInnerThread{ 0 };
  hv::parallelFor(8, 4,
    [&](int, int)
    {
      const std::thread::id self = std::this_thread::get_id();
      hv::parallelFor(5, 4,
        [&](int, int thread)
        {
          inner++;
          if (thread != 0 || std::this_thread::get_id() != self)
          {
            wrongInnerThread++;
          }
        });
    });
  HV_CHECK(inner == 40);
  HV_CHECK(wrongInnerThread == 0);

  // Two threads calling at once: both complete every item (one of them without the pool).
  std::atomic<int> total{ 0 };
  auto caller = [&]
  {
    for (int round = 0; round < 50; ++round)
    {
      hv::parallelFor(64, 3, [&](int, int) { total++; });
    }
  };
  std::thread a(caller);
  std::thread b(caller);
  a.join();
  b.join();
  HV_CHECK(total == 2 * 50 * 64);

  // An exception in an item stops the hand-out and reaches the caller; the pool still works.
  bool caught = false;
  try
  {
    hv::parallelFor(1000, 4,
      [](int item, int)
      {
        if (item == 10)
        {
          throw std::runtime_error("item 10");
        }
      });
  }
  catch (const std::runtime_error&)
  {
    caught = true;
  }
  HV_CHECK(caught);
  failures += checkOnce(100, 4);
  return failures == 0 ? 0 : 1;
}
