/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/fire
   FIRE 2.0 relaxation to mechanical equilibrium inside a run, on the
   translations and rotations of the atoms that a time integrator (fix
   membrane/nve or nve/bpm/sphere) moves: velocity mixing, power check, the
   restart after P <= 0, adaptive time step, and a convergence criterion on
   the largest force and torque that can end the run. Physics:
   membrane_fire_kernel.h (R1)-(R4); documentation: doc/fix_membrane_fire.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/fire,FixMembraneFire);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_FIRE_H
#define LMP_FIX_MEMBRANE_FIRE_H

#include "fix.h"
#include "membrane_fire_kernel.h"

namespace LAMMPS_NS {

class FixMembraneFire : public Fix {
 public:
  FixMembraneFire(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // The global vector, 0-based (f_ID[n + 1] in LAMMPS), doc/fix_membrane_fire.rst
  static constexpr int kVecFmax = 0;
  static constexpr int kVecTmax = 1;
  static constexpr int kVecPower = 2;
  static constexpr int kVecDt = 3;
  static constexpr int kVecAlpha = 4;
  static constexpr int kVecConverged = 5;
  static constexpr int kVecSteps = 6;
  static constexpr int kVecRestarts = 7;
  static constexpr int kVecSize = 8;

 protected:
  membrane::FireParams params;
  membrane::FireState state;
  double ftol, ttol;    // (R4); ttol < 0: ftol times the largest diameter of the group
  double tmax_factor, tmin_factor;    // dt bounds as multiples of the run's time step
  bool halt;                          // end the run at convergence
  double dt_md;                       // the run's time step, restored after each run
  bool started;                       // the relaxation has begun (velocities zeroed)
  bool converged, warned_stuck;
  double fmax, tmax, power;    // of the last step (global)

  void check_styles();
  void set_bounds();
  void set_timestep(double dt);
  void measure(membrane::FireSums &sums);
  void act(const membrane::FireAction &action);
};

}    // namespace LAMMPS_NS

#endif
#endif
