/* -*- c++ -*- ----------------------------------------------------------
   MEMBRANE package: fix membrane/box
   The six walls of a cube of side X(t) around the group: wall forces,
   elastic energy E_ext, work W_ext of the moving walls, packing fraction.
   Physics: membrane_wall_kernel.h; documentation: doc/fix_membrane_box.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/box,FixMembraneBox);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_BOX_H
#define LMP_FIX_MEMBRANE_BOX_H

#include "fix.h"

#include "membrane_contact_kernel.h"

#include <string>

namespace LAMMPS_NS {

class FixMembraneBox : public Fix {
 public:
  FixMembraneBox(class LAMMPS *, int, char **);
  ~FixMembraneBox() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  enum class Mode { ramp, variable, rate, pressure };

 private:
  Mode mode;
  membrane::ContactLaw law;
  double Yw;
  double X0, X1;           // ramp ends (ramp), or the initial side (rate, pressure)
  double dXdt;             // rate
  double P_target, tau;    // pressure
  char *vname;             // variable
  int ivar;
  double center[3];
  bool center_given;

  // ramp: fixed by the first run with N > 0 (or read from a restart file)
  bool ramp_latched;
  bigint ramp_begin, ramp_end;
  bool have_side;    // X holds a side length (set at the first setup or from a restart)

  double X;           // side length at the current step
  double Fsum;        // total wall force at the current step (global)
  double W_ext;       // cumulative work of the walls on the atoms
  double sums[10];    // global per-step sums, see fix_membrane_box.cpp
  double rmin;        // smallest radius in the group (wall-speed guard)
  bool speed_warned;

  enum class Stage { setup, step, minimize };
  void apply(Stage stage);
  double current_side();
  double next_side();
  void check_cube();
  void cube_smaller_than_sheet();
  std::string mode_name() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
