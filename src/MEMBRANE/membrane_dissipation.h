/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: the dissipated-energy tally E_d (D2) that fix
   membrane/damping and fix membrane/nve keep: each rank's sum since the run
   began, the global total over the ranks, and its restart record (LAMMPS
   glue: MPI and the restart file; the per-atom increment is
   membrane_damping_kernel.h)
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_DISSIPATION_H
#define LMP_MEMBRANE_DISSIPATION_H

#include "lmptype.h"

#include <cstdio>
#include <cstring>
#include <mpi.h>

namespace LAMMPS_NS {
namespace membrane_tally {

  constexpr int kTranslation = 0;
  constexpr int kRotation = 1;
  constexpr int kParts = 2;

  // one step's (or one thread's share of one step's) dissipated energy (D2)
  struct Dissipated {
    double energy[kParts] = {0.0, 0.0};
    void merge(const Dissipated &o)
    {
      for (int k = 0; k < kParts; k++) energy[k] += o.energy[k];
    }
  };

  class DissipationTally {
   public:
    void add(const Dissipated &step)
    {
      for (int k = 0; k < kParts; k++) local[k] += step.energy[k];
    }
    // part k (kTranslation, kRotation) or, with k < 0, the sum; global, at step `now`
    double value(MPI_Comm world, bigint now, int k = -1)
    {
      sum(world, now);
      return k < 0 ? global[kTranslation] + global[kRotation] : global[k];
    }
    // the restart record: one int (its size) and the two totals, written by rank 0
    void write(FILE *fp, MPI_Comm world, int me, bigint now)
    {
      valid_step = -1;
      sum(world, now);
      if (me != 0) return;
      const int size = kParts * sizeof(double);
      fwrite(&size, sizeof(int), 1, fp);
      fwrite(global, sizeof(double), kParts, fp);
    }
    void read(const char *buf)
    {
      std::memcpy(restarted, buf, kParts * sizeof(double));
      local[kTranslation] = local[kRotation] = 0.0;
      valid_step = -1;
    }

   private:
    double local[kParts] = {0.0, 0.0};        // this rank's tally since the run began
    double restarted[kParts] = {0.0, 0.0};    // the total read from a restart file
    double global[kParts] = {0.0, 0.0};       // totals, valid at step valid_step
    bigint valid_step = -1;

    void sum(MPI_Comm world, bigint now)
    {
      if (valid_step == now) return;
      MPI_Allreduce(local, global, kParts, MPI_DOUBLE, MPI_SUM, world);
      for (int k = 0; k < kParts; k++) global[k] += restarted[k];
      valid_step = now;
    }
  };

}    // namespace membrane_tally
}    // namespace LAMMPS_NS

#endif
