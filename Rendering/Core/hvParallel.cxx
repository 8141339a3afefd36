#include "hvParallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#define HV_PARALLEL_HAS_FORK 1
#else
#define HV_PARALLEL_HAS_FORK 0
#endif

namespace hv
{
namespace
{
using Work = std::function<void(int item, int thread)>;

/// True on a thread while it runs items of a parallelFor (the caller and the pool's threads): a
/// parallelFor called from inside one runs its items on that thread, in order.
thread_local bool InsideParallelFor = false;

/// The items of one parallelFor call, handed out one at a time to whoever asks next.
struct Job
{
  const Work* work = nullptr;
  int itemCount = 0;
  int participants = 0; ///< the caller plus this many - 1 pool threads
  std::atomic<int> next{ 0 };
  std::mutex errorMutex;
  std::exception_ptr error; ///< the first exception an item threw; no item starts after it

  /// Runs items until none is left; `thread` is the participant's index.
  void drain(int thread)
  {
    for (int item = this->next++; item < this->itemCount; item = this->next++)
    {
      try
      {
        (*this->work)(item, thread);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(this->errorMutex);
        if (!this->error)
        {
          this->error = std::current_exception();
        }
        this->next = this->itemCount;
      }
    }
  }
};

/**
 * Worker threads kept alive across calls (one frame's castRays and culling each call
 * parallelFor): a call wakes as many as it needs instead of starting and joining threads. The
 * pool grows to the largest count asked for; one call runs on it at a time (a second caller,
 * from another thread, starts threads of its own for that call, as parallelFor always did).
 *
 * The pool is never destroyed: its threads wait on a condition variable until the process
 * ends, so that no static destructor joins threads at exit. A process forked from one that had
 * a pool starts a new one (the child has none of the parent's threads).
 */
class ThreadPool
{
public:
  static ThreadPool& instance()
  {
    static std::mutex creation;
    static ThreadPool* pool = nullptr;
    std::lock_guard<std::mutex> lock(creation);
#if HV_PARALLEL_HAS_FORK
    if (pool && pool->Owner != getpid())
    {
      pool = nullptr; // a forked child: the parent's pool (and its threads) are not ours
    }
#endif
    if (!pool)
    {
      pool = new ThreadPool;
    }
    return *pool;
  }

  /// Runs `job` on the calling thread and job.participants - 1 pool threads; false (nothing
  /// run) when another call holds the pool.
  bool tryRun(Job& job)
  {
    std::unique_lock<std::mutex> running(this->Running, std::try_to_lock);
    if (!running.owns_lock())
    {
      return false;
    }
    const int helpers = job.participants - 1;
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      while (static_cast<int>(this->Threads.size()) < helpers)
      {
        const int index = static_cast<int>(this->Threads.size());
        this->Threads.emplace_back([this, index] { this->serve(index); });
      }
      this->Current = &job;
      this->Helpers = helpers;
      ++this->Generation;
    }
    this->Wake.notify_all();
    job.drain(0);
    // Every item has been handed out. Close the job to helpers that have not woken up yet (they
    // would find nothing left) and wait only for those that took part.
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Current = nullptr;
    this->Done.wait(lock, [this] { return this->Busy == 0; });
    return true;
  }

private:
  ThreadPool() = default;

  /// Pool thread `index`: participant index + 1 of every job that wants more than index + 1 and
  /// is still open when the thread wakes up.
  void serve(int index)
  {
    InsideParallelFor = true;
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(this->Mutex);
    for (;;)
    {
      this->Wake.wait(lock, [&] { return this->Generation != seen; });
      seen = this->Generation;
      Job* job = this->Current;
      if (!job || index >= this->Helpers)
      {
        continue; // not needed by this job, or it is over
      }
      ++this->Busy;
      lock.unlock();
      job->drain(index + 1);
      lock.lock();
      if (--this->Busy == 0)
      {
        this->Done.notify_one();
      }
    }
  }

  std::mutex Running; ///< held by the call that uses the pool
  std::mutex Mutex;   ///< guards what follows
  std::condition_variable Wake;
  std::condition_variable Done;
  std::vector<std::thread> Threads;
  Job* Current = nullptr;     ///< the job helpers may still join; null once it is closed
  int Helpers = 0;            ///< pool threads the current job uses
  int Busy = 0;               ///< of those, the ones that joined and have not finished
  std::uint64_t Generation = 0; ///< one more for every job
#if HV_PARALLEL_HAS_FORK
  pid_t Owner = getpid();
#endif
};

/// parallelFor's former way, for a call that finds the pool in use: threads of its own.
void runOnOwnThreads(Job& job)
{
  std::vector<std::thread> helpers;
  helpers.reserve(job.participants - 1);
  for (int t = 1; t < job.participants; ++t)
  {
    helpers.emplace_back(
      [&job, t]
      {
        InsideParallelFor = true;
        job.drain(t);
      });
  }
  job.drain(0);
  for (auto& helper : helpers)
  {
    helper.join();
  }
}
}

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
  if (workerCount == 1 || InsideParallelFor)
  {
    // One worker, or a call from inside an item: this thread runs every item, in order.
    for (int item = 0; item < itemCount; ++item)
    {
      work(item, 0);
    }
    return;
  }
  Job job;
  job.work = &work;
  job.itemCount = itemCount;
  job.participants = workerCount;
  {
    struct Inside
    {
      Inside() { InsideParallelFor = true; }
      ~Inside() { InsideParallelFor = false; }
    } inside;
    if (!ThreadPool::instance().tryRun(job))
    {
      runOnOwnThreads(job);
    }
  }
  if (job.error)
  {
    std::rethrow_exception(job.error);
  }
}
}
