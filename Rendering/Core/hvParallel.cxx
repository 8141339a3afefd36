#include "hvParallel.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace hv
{
int hardwareThreads()
{
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallelFor(int itemCount, int threads, const std::function<void(int item, int thread)>& work)
{
  if (itemCount <= 0)
  {
    return;
  }
  const int workerCount = std::min(itemCount, threads > 0 ? threads : hardwareThreads());
  std::atomic<int> next{ 0 };
  auto worker = [&](int thread)
  {
    for (int item = next++; item < itemCount; item = next++)
    {
      work(item, thread);
    }
  };
  std::vector<std::thread> helpers;
  helpers.reserve(workerCount - 1);
  for (int t = 1; t < workerCount; ++t)
  {
    helpers.emplace_back(worker, t);
  }
  worker(0);
  for (auto& helper : helpers)
  {
    helper.join();
  }
}
}
