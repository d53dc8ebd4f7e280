/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/nve/omp (see the header)
------------------------------------------------------------------------- */

#include "fix_membrane_nve_omp.h"

#include "comm.h"

#include "membrane_omp.h"

using namespace LAMMPS_NS;

FixMembraneNVEOMP::FixMembraneNVEOMP(LAMMPS *lmp, int narg, char **arg) :
    FixMembraneNVE(lmp, narg, arg)
{
}

void FixMembraneNVEOMP::initial_atoms()
{
  membrane::thread_for(integrated_atoms(), comm->nthreads, [this](int from, int to, int) {
    initial_range(from, to);
  });
}

void FixMembraneNVEOMP::final_atoms(bool tally, Dissipated &step)
{
  step.merge(membrane::thread_sum<Dissipated>(integrated_atoms(), comm->nthreads,
                                              [&](int from, int to, Dissipated &part) {
                                                final_range(from, to, tally, part);
                                              }));
}
