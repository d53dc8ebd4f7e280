/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/damping
   Viscous force -gamma_t v and torque -gamma_r omega, with the dissipated
   energy tallied. Physics: membrane_damping_kernel.h;
   documentation: doc/fix_membrane_damping.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/damping,FixMembraneDamping);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_DAMPING_H
#define LMP_FIX_MEMBRANE_DAMPING_H

#include "fix.h"
#include "membrane_dissipation.h"

namespace LAMMPS_NS {

class FixMembraneDamping : public Fix {
 public:
  FixMembraneDamping(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  double gamma_t, gamma_r;
  double inertia_prefactor;    // I = c m r^2 of the integrator (0.4 sphere, 0.5 disc)
  membrane_tally::DissipationTally tally_;    // E_d (D2) since the run began, restart-safe

  using Dissipated = membrane_tally::Dissipated;
  void apply(bool tally);
  // the damping of every local atom (the /omp style: over threads)
  virtual void damp_atoms(bool tally, Dissipated &step);
  void damp_range(int from, int to, bool tally, Dissipated &step);
};

}    // namespace LAMMPS_NS

#endif
#endif
