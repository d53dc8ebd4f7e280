/* ----------------------------------------------------------------------
   MEMBRANE package: bond_style membrane/beam/omp (see the header)
------------------------------------------------------------------------- */

#include "bond_membrane_beam_omp.h"

#include "atom.h"
#include "comm.h"
#include "neighbor.h"
#include "suffix.h"

#include <algorithm>

using namespace LAMMPS_NS;

BondMembraneBeamOMP::BondMembraneBeamOMP(LAMMPS *lmp) : BondMembraneBeam(lmp), ThrOMP(lmp, THR_BOND)
{
  suffix_flag |= Suffix::OMP;
}

/* ----------------------------------------------------------------------
   the references of new bonds are taken before the threads start (they
   write history rows of both ends' atoms), at the steps that rebuilt the
   bond list; each thread then runs the plain style's loop on its range
------------------------------------------------------------------------- */

void BondMembraneBeamOMP::compute(int eflag, int vflag)
{
  const bool first = begin_compute(eflag, vflag);
  // a bond can be new only in a rebuilt bond list (neighbor->ago 0: this step's build)
  if (neighbor->ago == 0) store_new_bonds();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int nbonds = neighbor->nbondlist;
  // each thread's energy and virial (ThrData keeps its own private), summed in thread order
  thread_sums.assign(nthreads, ThreadSums{});
  double max_strain = local_max_strain;
#if defined(_OPENMP)
#pragma omp parallel reduction(max : max_strain)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nbonds, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    // the thread's per-atom copies: ev_setup_thr's offsets into this style's arrays
    ThreadSums &own = thread_sums[tid];
    Tally tally{thr->get_f(),
                thr->get_torque(),
                own.energy,
                own.virial,
                eflag_atom ? eatom + static_cast<bigint>(tid) * nall : nullptr,
                vflag_atom ? vatom + static_cast<bigint>(tid) * nall : nullptr};
    if (ito > ifrom) max_strain = std::max(max_strain, compute_bonds(ifrom, ito, tally));
    thr->timer(Timer::BOND);
    reduce_thr(this, eflag, vflag, thr);
  }
  for (const ThreadSums &own : thread_sums) {
    energy += own.energy;
    for (int k = 0; k < 6; k++) virial[k] += own.virial[k];
  }
  local_max_strain = max_strain;
  end_compute(first);
}
