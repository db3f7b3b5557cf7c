// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_PARALLEL_TASKS_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_PARALLEL_TASKS_H

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The limit set by Thread_limit (0: none).
inline std::atomic<int>& global_thread_limit()
{
  static std::atomic<int> limit{0};
  return limit;
}

// A limit for the calling thread only (0: none), below the global one: two solves that race
// share the threads between them.
inline int& local_thread_limit()
{
  thread_local int limit = 0;
  return limit;
}

// The threads that parallel code started by the calling thread may use.
inline int available_threads()
{
  static const unsigned cores = std::thread::hardware_concurrency();  // a system call: asked once
  int threads = cores > 0 ? int(cores) : 1;
  if(const int global = global_thread_limit().load()) threads = global;
  if(const int local = local_thread_limit()) threads = (std::min)(threads, local);
  return (std::max)(threads, 1);
}

// Sets the calling thread's limit while it lives.
class Local_thread_limit
{
public:
  explicit Local_thread_limit(int threads) : m_saved(local_thread_limit()) { local_thread_limit() = threads; }
  Local_thread_limit(const Local_thread_limit&) = delete;
  Local_thread_limit& operator=(const Local_thread_limit&) = delete;
  ~Local_thread_limit() { local_thread_limit() = m_saved; }
private:
  int m_saved;
};

// Calls task(i, worker) for every i < parent.size(), each after the tasks whose parent it is
// (parent[i] > i, or -1 for a root), on at most `threads` threads; `worker` < threads names the
// thread, for its work space. Stops at the first task that returns false (then returns false)
// or throws (rethrown once all threads have stopped).
template <typename Task>
bool run_task_tree(const std::vector<std::ptrdiff_t>& parent, int threads, Task task)
{
  const std::size_t n = parent.size();
  threads = int((std::min)(n, std::size_t((std::max)(threads, 1))));
  if(threads <= 1)
  {
    for(std::size_t i = 0; i < n; ++i)
      if(!task(i, 0)) return false;
    return true;
  }
  std::vector<std::size_t> pending(n, 0), ready;
  for(std::size_t i = 0; i < n; ++i)
    if(parent[i] >= 0) ++pending[std::size_t(parent[i])];
  for(std::size_t i = n; i-- > 0;)
    if(pending[i] == 0) ready.push_back(i);
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t done = 0;
  bool failed = false;
  std::exception_ptr error;
  auto work = [&](int worker) {
    std::unique_lock<std::mutex> lock(mutex);
    for(;;)
    {
      changed.wait(lock, [&] { return !ready.empty() || done == n || failed; });
      if(done == n || failed) return;
      const std::size_t i = ready.back();
      ready.pop_back();
      lock.unlock();
      bool ok = false;
      try
      {
        ok = task(i, worker);
      }
      catch(...)
      {
        lock.lock();
        if(!error) error = std::current_exception();
        failed = true;
        changed.notify_all();
        return;
      }
      lock.lock();
      ++done;
      if(!ok)
        failed = true;
      else if(parent[i] >= 0 && --pending[std::size_t(parent[i])] == 0)
        ready.push_back(std::size_t(parent[i]));
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for(int k = 1; k < threads; ++k) pool.emplace_back(work, k);
  work(0);
  for(std::thread& t : pool) t.join();
  if(error) std::rethrow_exception(error);
  return !failed;
}

// Calls task(i) for every i < count, on at most `threads` threads (the calling one among
// them), in any order; the first exception thrown is rethrown once all threads have stopped.
template <typename Task>
void run_tasks(std::size_t count, int threads, Task task)
{
  run_task_tree(std::vector<std::ptrdiff_t>(count, -1), threads, [&](std::size_t i, int) {
    task(i);
    return true;
  });
}

// Loops over n items cut into chunks of a fixed size, whatever the threads, so that callers
// that combine the chunks' results in chunk order get the same bits on any number of threads.
constexpr std::size_t chunk_size = 1024;
// Below this many items a loop stays on the calling thread: starting threads costs tens of
// microseconds each.
constexpr std::size_t parallel_items = 4096;

inline std::size_t number_of_chunks(std::size_t n) { return (n + chunk_size - 1) / chunk_size; }

// Calls part(chunk, begin, end) for each chunk of [0, n); in parallel with `parallel` where n
// is at least `parallel_items`.
template <typename Part>
void for_each_chunk(std::size_t n, bool parallel, Part part)
{
  const int threads = parallel && n >= parallel_items ? available_threads() : 1;
  run_tasks(number_of_chunks(n), threads, [&](std::size_t c) {
    part(c, c * chunk_size, (std::min)(n, (c + 1) * chunk_size));
  });
}

// The sum over the chunks of [0, n) of sum(begin, end), added in chunk order.
template <typename Sum>
double chunked_sum(std::size_t n, bool parallel, Sum sum)
{
  std::vector<double> part(number_of_chunks(n), 0.);
  for_each_chunk(n, parallel, [&](std::size_t c, std::size_t begin, std::size_t end) { part[c] = sum(begin, end); });
  double total = 0;
  for(double s : part) total += s;
  return total;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_PARALLEL_TASKS_H
