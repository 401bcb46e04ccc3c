// Work shared over threads with OpenMP. Callers cut work into pieces whose boundaries do not depend on the thread
// count and compute each piece the same way whichever thread runs it, so results are identical for any count.
#pragma once
#include <cstdint>
#include <exception>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cobra {

// 0 means every core the machine offers.
inline int resolve_thread_count(int requested) {
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_num_procs();
#else
  (void)requested;
  return 1;
#endif
}

// Runs fn(i) for i in [0, count) on up to `threads` threads. An exception in any piece is rethrown here once all
// have stopped (the lowest-numbered piece's, so the error does not depend on the schedule either). Pieces start in
// increasing order (one at a time to whichever thread is free), which lets a piece wait for an earlier one.
template <class Fn>
void parallel_for(int64_t count, int threads, Fn&& fn) {
  if (count <= 0) return;
  if (threads <= 1 || count == 1) {
    for (int64_t i = 0; i < count; ++i) fn(i);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<size_t>(count));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int64_t i = 0; i < count; ++i) {
    try {
      fn(i);
    } catch (...) {
      errors[size_t(i)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace cobra
