/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/box/omp (see the header)
------------------------------------------------------------------------- */

#include "fix_membrane_box_omp.h"

#include "atom.h"
#include "comm.h"

#include "membrane_omp.h"

using namespace LAMMPS_NS;

FixMembraneBoxOMP::FixMembraneBoxOMP(LAMMPS *lmp, int narg, char **arg) :
    FixMembraneBox(lmp, narg, arg)
{
}

void FixMembraneBoxOMP::wall_atoms(WallSums &local)
{
  local.merge(membrane::thread_sum<WallSums>(atom->nlocal, comm->nthreads,
                                             [&](int from, int to, WallSums &part) {
                                               wall_range(from, to, part);
                                             }));
}
