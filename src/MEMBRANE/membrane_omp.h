/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: what the /omp variants of the fixes share (no LAMMPS
   includes). The pair and bond variants use the OPENMP package's ThrOMP.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_OMP_H
#define MEMBRANE_OMP_H

#include <algorithm>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace membrane {

// Thread tid's share [from, to) of [0, n) split into nthreads contiguous ranges (as the
// OPENMP package's loop_setup_thr splits a loop).
inline void thread_range(int n, int nthreads, int tid, int &from, int &to)
{
  const int chunk = (n + nthreads - 1) / nthreads;
  from = std::min(n, tid * chunk);
  to = std::min(n, from + chunk);
}

// body(from, to, tid) on each of nthreads OpenMP threads' share [from, to) of [0, n)
template <class Body> void thread_for(int n, int nthreads, const Body &body)
{
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads)
  {
    int from, to;
    const int tid = omp_get_thread_num();
    thread_range(n, nthreads, tid, from, to);
    body(from, to, tid);
  }
#else
  (void) nthreads;
  body(0, n, 0);
#endif
}

// body(from, to, partial) on each of nthreads OpenMP threads' share of [0, n), each into
// its own Partial; the partials are then merged in thread order (Partial::merge), so that
// the result depends on the thread count only, not on the threads' timing.
template <class Partial, class Body> Partial thread_sum(int n, int nthreads, const Body &body)
{
  std::vector<Partial> partial(std::max(nthreads, 1));
  thread_for(n, nthreads, [&](int from, int to, int tid) {
    body(from, to, partial[tid]);
  });
  for (std::size_t t = 1; t < partial.size(); t++) partial[0].merge(partial[t]);
  return partial[0];
}

}    // namespace membrane

#endif
