/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: pair_style membrane/contact/omp (see the header)
------------------------------------------------------------------------- */

#include "pair_membrane_contact_omp.h"

#include "atom.h"
#include "comm.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairMembraneContactOMP::PairMembraneContactOMP(LAMMPS *lmp) :
    PairMembraneContact(lmp), MembraneThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
}

void PairMembraneContactOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  thread_loop(this, eflag, vflag, list->inum, comm->nthreads, atom->nlocal + atom->nghost, eatom,
              vatom, Timer::PAIR, [&](int ifrom, int ito, int, ThrData *thr) {
                eval(ifrom, ito, thr->get_f(), thr);
              });
}

void PairMembraneContactOMP::tally_contact(ThrData *thr, int i, int j, int nlocal, int newton_pair,
                                           double evdwl, double fpair, double delx, double dely,
                                           double delz)
{
  ev_tally_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz, thr);
}
