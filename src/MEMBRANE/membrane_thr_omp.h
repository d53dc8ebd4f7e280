/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: the OPENMP package's per-thread set-up, written once
   for the /omp styles with a ThrOMP loop (membrane/beam/omp,
   membrane/contact/omp): each thread takes its share of n items
   (loop_setup_thr), its ThrData and its slices of the per-atom energy and
   virial (ev_setup_thr), runs the style's own loop on that range, and meets
   the others in reduce_thr(), which sums the threads' forces when this is
   the last /omp style of the step.
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_THR_OMP_H
#define LMP_MEMBRANE_THR_OMP_H

#include "fix_omp.h"
#include "thr_data.h"
#include "thr_omp.h"
#include "timer.h"

namespace LAMMPS_NS {

class MembraneThrOMP : public ThrOMP {
 public:
  MembraneThrOMP(LAMMPS *lmp, int thr_style) : ThrOMP(lmp, thr_style) {}

 protected:
  // body(ifrom, ito, tid, thr) on every thread; `style` is the Bond or Pair (this), its per-atom
  // arrays eatom/vatom, nall = nlocal + nghost, `section` the timer the threads' time goes to
  template <class Body>
  void thread_loop(void *style, int eflag, int vflag, int n, int nthreads, int nall, double *eatom,
                   double **vatom, Timer::ttype section, const Body &body)
  {
#if defined(_OPENMP)
#pragma omp parallel
#endif
    {
      int ifrom, ito, tid;
      loop_setup_thr(ifrom, ito, tid, n, nthreads);
      ThrData *thr = fix->get_thr(tid);
      thr->timer(Timer::START);
      ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
      body(ifrom, ito, tid, thr);
      thr->timer(section);
      reduce_thr(style, eflag, vflag, thr);
    }
  }
};

}    // namespace LAMMPS_NS

#endif
