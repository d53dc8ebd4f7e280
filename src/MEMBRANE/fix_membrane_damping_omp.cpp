/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/damping/omp (see the header)
------------------------------------------------------------------------- */

#include "fix_membrane_damping_omp.h"

#include "atom.h"
#include "comm.h"

#include "membrane_omp.h"

using namespace LAMMPS_NS;

FixMembraneDampingOMP::FixMembraneDampingOMP(LAMMPS *lmp, int narg, char **arg) :
    FixMembraneDamping(lmp, narg, arg)
{
}

void FixMembraneDampingOMP::damp_atoms(bool tally, Dissipated &step)
{
  step.merge(membrane::thread_sum<Dissipated>(atom->nlocal, comm->nthreads,
                                              [&](int from, int to, Dissipated &part) {
                                                damp_range(from, to, tally, part);
                                              }));
}
