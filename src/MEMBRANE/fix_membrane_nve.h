/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/nve
   Velocity Verlet of bpm/sphere atoms (translation, rotation, orientation)
   with the viscous damping of fix membrane/damping and its E_d tally fused
   into the same two passes over the atoms. Physics:
   membrane_integrator_kernel.h (I1)-(I4), membrane_damping_kernel.h (D1),
   (D2); documentation: doc/fix_membrane_nve.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/nve,FixMembraneNVE);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_NVE_H
#define LMP_FIX_MEMBRANE_NVE_H

#include "fix.h"
#include "membrane_dissipation.h"
#include "membrane_integrator_kernel.h"

namespace LAMMPS_NS {

class FixMembraneNVE : public Fix {
 public:
  FixMembraneNVE(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // I = inertia_prefactor() m r^2: 0.4 (solid sphere), 0.5 with the keyword disc
  double inertia_prefactor() const { return inertia; }
  membrane::OrientationUpdate rotation() const { return rule; }

 protected:
  double gamma_t, gamma_r;    // (D1): 0 0 without the keyword damp
  double inertia;
  membrane::OrientationUpdate rule;
  double dtv, dtf;    // dt and dt/2 (the stock fix's names)
  membrane_tally::DissipationTally tally_;
  using Dissipated = membrane_tally::Dissipated;

  int integrated_atoms() const;
  // the two passes over the local atoms [from, to) (the /omp style: over threads)
  virtual void initial_atoms();
  virtual void final_atoms(bool tally, Dissipated &step);
  void initial_range(int from, int to);
  void final_range(int from, int to, bool tally, Dissipated &step);
  void damp_range(int from, int to);
};

}    // namespace LAMMPS_NS

#endif
#endif
