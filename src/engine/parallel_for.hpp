// The engine's one way to run a loop on several threads: body(i) for i in [0, n).
//
// On `threads` OpenMP threads when threads > 1 and n > serialUpTo; otherwise a plain loop on
// the calling thread, with no OpenMP region at all. That is the point of this function: a
// region that an if() clause or num_threads(1) keeps serial still starts and ends a team, and
// libgomp ends a team by waking its barrier with a futex system call whether or not anyone
// waits. Measured on the formula-A bend test on one thread: five regions a step, 303,654
// futex calls in 60,600 steps, 8 % of the run in libgomp and the kernel.
//
// Each index is one independent piece of work that writes its own slots (the callers' loops
// over bonds, contact points and bodies), so the two paths compute the same values; schedule
// static keeps the split a function of n and threads alone.
#pragma once

namespace rm {

template <class Body>
inline void parallelFor(int n, int threads, int serialUpTo, const Body& body) {
  if (threads > 1 && n > serialUpTo) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  for (int i = 0; i < n; ++i) body(i);
}

}  // namespace rm
