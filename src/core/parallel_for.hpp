#pragma once
// One parallel-for for the whole tool: tasks 0 .. count-1 handed out in order
// to `threads` threads (the caller's among them), each taking the next task
// when it finishes one, so uneven tasks balance. Results that must not depend
// on the thread count go into per-task slots, never into shared accumulators.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace stipple {

// Runs work(task, slot) for every task; slot < threads names the running
// thread (the caller's is 0), for scratch kept per thread. The first exception
// a task throws stops the handing out of tasks and is rethrown here once every
// thread is done.
template <class Work>
void parallelForWithSlot(size_t count, unsigned threads, Work&& work) {
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureLock;
  auto worker = [&](unsigned slot) {
    for (size_t task; (task = next++) < count;) {
      try {
        work(task, slot);
      } catch (...) {
        const std::lock_guard lock(failureLock);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  const size_t workers = std::clamp<size_t>(threads, 1, std::max<size_t>(count, 1));
  std::vector<std::thread> pool;
  pool.reserve(workers);
  // A thread the system cannot create (std::system_error, EAGAIN: no memory for its
  // stack, or the process limit) is left out: the others take its tasks, and the
  // results do not depend on the thread count. An escaping exception would have
  // destroyed the joinable threads already started, which is std::terminate.
  try {
    for (size_t t = 1; t < workers; ++t) pool.emplace_back(worker, static_cast<unsigned>(t));
  } catch (const std::system_error&) {
  }
  worker(0);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// Runs work(task) for every task, as above.
template <class Work>
void parallelFor(size_t count, unsigned threads, Work&& work) {
  parallelForWithSlot(count, threads, [&work](size_t task, unsigned) { work(task); });
}

}  // namespace stipple
