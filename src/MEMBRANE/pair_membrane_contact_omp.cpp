/* ----------------------------------------------------------------------
   MEMBRANE package: pair_style membrane/contact/omp (see the header)
------------------------------------------------------------------------- */

#include "pair_membrane_contact_omp.h"

#include "atom.h"
#include "comm.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairMembraneContactOMP::PairMembraneContactOMP(LAMMPS *lmp) :
    PairMembraneContact(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
}

void PairMembraneContactOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;
#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    eval(ifrom, ito, thr->get_f(), thr);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
}

void PairMembraneContactOMP::tally_contact(ThrData *thr, int i, int j, int nlocal, int newton_pair,
                                           double evdwl, double fpair, double delx, double dely,
                                           double delz)
{
  ev_tally_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz, thr);
}
