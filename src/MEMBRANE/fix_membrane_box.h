/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/box
   The six walls of a cube of side X(t) (or a spherical shell of diameter
   X(t), shape sphere) around the group: wall forces,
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

#include <algorithm>
#include <limits>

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

  // distance of a point to the nearest wall at the current step ((W1) cube, (W5) shell;
  // negative outside), for the sites bulk D of compute membrane/bending; false before the
  // first setup has set the side
  bool wall_distance(const double x[3], double &distance) const;

  enum class Mode { ramp, variable, rate, pressure };
  enum class Shape { cube, sphere };    // X: the cube's side, or the shell's diameter D

  // The global vector, 0-based (f_ID[n + 1] in LAMMPS): the one definition of the order that
  // doc/fix_membrane_box.rst lists and tools/membrane's column defaults use
  // (tests/docs/test_box_outputs.py checks both against these).
  static constexpr int kVecSide = 0;
  static constexpr int kVecForce = 1;
  static constexpr int kVecWall0 = 2;    // 2..7: xlo xhi ylo yhi zlo zhi
  static constexpr int kVecEnergy = 8;
  static constexpr int kVecWork = 9;
  static constexpr int kVecPhi = 10;
  static constexpr int kVecContacts = 11;
  static constexpr int kVecPressure = 12;
  static constexpr int kVecSize = 13;

 protected:
  Mode mode;
  Shape shape;
  membrane::ContactLaw law;
  double Yw;
  double X0, X1;           // ramp ends (ramp), or the initial side (rate, pressure)
  double dXdt;             // rate
  double P_target, tau;    // pressure
  char *vname;             // variable
  int ivar;
  double center[3];
  bool center_given;

  // ramp: fixed by the first run with N > 0 (or read from a restart file); by_run: that run
  // had no start/stop keywords (a later run past the ramp's end warns, once)
  bool ramp_latched, ramp_by_run, ramp_warned;
  bigint ramp_begin, ramp_end;
  bool have_side;    // X holds a side length (set at the first setup or from a restart)

  double X;        // side length at the current step
  double Fsum;     // total wall force at the current step (global)
  double W_ext;    // cumulative work of the walls on the atoms
  // per-step sums over the atoms of the group, reduced over the ranks
  static constexpr int kSumWall0 = 0;    // 0..5 wall forces
  static constexpr int kSumEnergy = 6;
  static constexpr int kSumContacts = 7;
  static constexpr int kSumD3 = 8;    // sum of d^3 (packing fraction)
  static constexpr int kSumEscaped = 9;
  static constexpr int kSumConjugate = 10;    // shell: sum of F_R,i (W6), the work's force
  static constexpr int kNumSums = 11;
  double sums[kNumSums];
  double Fwork;    // the force of the work (W3): Fsum (cube), F_R (W6, shell)
  double rmin;     // smallest radius in the group (wall-speed guard)
  double rmax;     // largest radius in the group (the hertz shell needs D > 2 rmax)
  bool speed_warned;

  // what the atoms of a range add to one step (wall_range): the sums above, the global
  // virial (xx yy zz xy xz yz; the cube's is diagonal), the smallest ID of an atom outside
  struct WallSums {
    double sums[kNumSums] = {};
    double virial[6] = {};
    tagint escaped_tag = std::numeric_limits<tagint>::max();
    void merge(const WallSums &o)
    {
      for (int k = 0; k < kNumSums; k++) sums[k] += o.sums[k];
      for (int k = 0; k < 6; k++) virial[k] += o.virial[k];
      escaped_tag = std::min(escaped_tag, o.escaped_tag);
    }
  };

  void parse_keywords(int narg, char **arg);
  int parse_size(int iarg, int narg, char **arg);
  int parse_rate(int iarg, int narg, char **arg);
  int parse_pressure(int iarg, int narg, char **arg);
  void check_system();
  void default_center();
  void latch_ramp();

  enum class Stage { setup, step, minimize };
  void apply(Stage stage);
  // the walls on every local atom (the /omp style: over threads)
  virtual void wall_atoms(WallSums &);
  void wall_range(int from, int to, WallSums &);
  template <Shape S> void wall_loop(int from, int to, WallSums &);
  double current_side();
  double next_side();
  double mean_pressure() const;
  void check_cube();
  void cube_smaller_than_sheet();
  void shell_smaller_than_sheet();
};

}    // namespace LAMMPS_NS

#endif
#endif
