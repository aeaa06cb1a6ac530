// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_PARALLEL_FOR_H
#define CGAL_BOF_INTERNAL_PARALLEL_FOR_H

// The one parallel layer of CGAL_bof. Every parallel loop of the library goes through
// `parallel_for()` or `parallel_chunks()` below; nothing else starts a thread.
//
// Conventions:
// - Backend: oneTBB when the program is linked with it (`CGAL_LINKED_WITH_TBB`, which
//   `CGAL::TBB_support` defines; CGAL_bof's CMake target links it when TBB is found). Without
//   TBB every loop runs on the calling thread, in index order.
// - `threads` is the number of threads a loop may use: 0 means all the cores TBB sees
//   (`tbb::this_task_arena::max_concurrency()`); a loop never uses more threads than it has
//   iterations.
// - Nesting: a loop started from inside another loop of this layer runs on the threads of the
//   enclosing loop (the same TBB arena, with task isolation: a thread waiting for the inner loop
//   only takes inner iterations). It never starts threads of its own, so the number of threads
//   running at once is at most the request of the outermost loop; an inner request of 1 (or an
//   enclosing loop that runs on one thread) makes the inner loop sequential.
// - Errors: if iterations throw, the loop stops handing out iterations and the first exception
//   caught is rethrown to the caller, with its type (Invalid_input, Numerical_error,
//   std::bad_alloc, ...). With more than one thread "first" is the first one caught in time.
// - Determinism: the layer decides only which thread runs which iteration. Bodies that write
//   only to data owned by their index give results independent of the thread count; the
//   library's loops are written so.

#include <algorithm>
#include <cstddef>

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#endif

namespace CGAL_bof {
namespace internal {

// The thread budget of the loop the current thread is running an iteration of (0: none).
inline std::size_t& parallel_region_budget()
{
  static thread_local std::size_t budget = 0;
  return budget;
}

// Sets the region budget of the current thread for its lifetime (restores the previous one).
class Parallel_region_guard
{
public:
  explicit Parallel_region_guard(std::size_t budget) : m_previous(parallel_region_budget())
  {
    parallel_region_budget() = budget;
  }
  ~Parallel_region_guard() { parallel_region_budget() = m_previous; }
  Parallel_region_guard(const Parallel_region_guard&) = delete;
  Parallel_region_guard& operator=(const Parallel_region_guard&) = delete;

private:
  std::size_t m_previous;
};

// The number of threads available to a loop outside any other loop (at least 1).
inline std::size_t available_threads()
{
#if defined(CGAL_LINKED_WITH_TBB)
  const int c = tbb::this_task_arena::max_concurrency();
  return c > 0 ? static_cast<std::size_t>(c) : 1;
#else
  return 1;
#endif
}

// The number of threads a loop asking for `requested` (0: all) would use here, before the cap
// by its number of iterations.
inline std::size_t resolve_threads(std::size_t requested)
{
  const std::size_t enclosing = parallel_region_budget();
  if(enclosing != 0) return requested == 0 ? enclosing : (std::min)(requested, enclosing);
#if defined(CGAL_LINKED_WITH_TBB)
  return requested == 0 ? available_threads() : requested;
#else
  return 1;
#endif
}

// Calls f(begin, end) on disjoint chunks covering [0, n), on at most `threads` threads (see the
// conventions above). `grain` is the smallest chunk TBB may hand out. On one thread f is called
// once, with (0, n), so a body may keep one workspace per call.
template <class F>
void parallel_chunks(std::size_t n, std::size_t threads, const F& f, [[maybe_unused]] std::size_t grain = 1)
{
  if(n == 0) return;
  const std::size_t t = (std::min)(resolve_threads(threads), n);
  if(t <= 1)
  {
    Parallel_region_guard guard(1);
    f(std::size_t(0), n);
    return;
  }
#if defined(CGAL_LINKED_WITH_TBB)
  const bool nested = parallel_region_budget() != 0;
  const std::size_t budget = nested ? parallel_region_budget() : t;
  auto loop = [&]() {
    tbb::this_task_arena::isolate([&]() {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, (std::max<std::size_t>)(grain, 1)),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          Parallel_region_guard guard(budget);
                          f(r.begin(), r.end());
                        });
    });
  };
  if(nested)
    loop(); // the enclosing loop's arena: no new thread
  else
  {
    tbb::task_arena arena(static_cast<int>(t));
    arena.execute(loop);
  }
#else
  Parallel_region_guard guard(1);
  f(std::size_t(0), n);
#endif
}

// Whether the loop the current thread works for is being cancelled (an iteration threw).
inline bool parallel_loop_is_cancelled()
{
#if defined(CGAL_LINKED_WITH_TBB)
  return parallel_region_budget() > 1 && tbb::is_current_task_group_canceling();
#else
  return false;
#endif
}

// Calls f(i) for every i in [0, n), on at most `threads` threads (see the conventions above).
// After an iteration threw, the other threads stop at their next iteration.
template <class F>
void parallel_for(std::size_t n, std::size_t threads, const F& f)
{
  parallel_chunks(n, threads, [&f](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i)
    {
      if(parallel_loop_is_cancelled()) return;
      f(i);
    }
  });
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_PARALLEL_FOR_H
