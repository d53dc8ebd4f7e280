/* -*- c++ -*- ----------------------------------------------------------
   MEMBRANE package: bond_style membrane/beam
   Corotational Euler-Bernoulli / Timoshenko beam between two rotating spheres.
   Physics: membrane_beam_kernel.h; documentation: doc/bond_membrane_beam.rst
------------------------------------------------------------------------- */

#ifndef LMP_BOND_MEMBRANE_BEAM_H
#define LMP_BOND_MEMBRANE_BEAM_H

#include "bond_bpm.h"

#include "membrane_beam_kernel.h"

#include <vector>

namespace LAMMPS_NS {

class BondMembraneBeam : public BondBPM {
 public:
  BondMembraneBeam(class LAMMPS *);
  ~BondMembraneBeam() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  void settings(int, char **) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // Values kept per bond by fix BOND_HISTORY: L0, then e2 and e3 of the reference bond
  // frame in the body frame of end 1 (smaller atom ID) and of end 2.
  static constexpr int kHistoryL0 = 0;
  static constexpr int kHistoryEnd1 = 1;
  static constexpr int kHistoryEnd2 = 7;
  static constexpr int kHistorySize = 13;

 protected:
  membrane::BeamTheory theory;
  double *youngs, *poisson, *width, *thickness;    // per bond type
  membrane::BeamSection *section;                  // per bond type, from the four above
  std::vector<membrane::Rotation> rotations;       // R(q) per owned + ghost atom, per step
  struct CachedStiffness {                         // per bond-list entry
    int type = 0;                                  // 0: not yet computed
    double L0 = 0.0;
    membrane::BeamStiffness k{};
  };
  std::vector<CachedStiffness> stiffness_cache;

  void allocate();
  void store_data();
  void store_bond(int n, int i1, int i2);
  void take_reference(int i1, int i2, const double *dx, membrane::BeamReference &ref) const;
  void evaluate(int i1, int i2, const double *history, const membrane::Rotation &R1,
                const membrane::Rotation &R2, const membrane::BeamStiffness &,
                membrane::BeamResult &) const;
  const membrane::BeamStiffness &stiffness_of(int n, int type, double L0);
  void update_rotations();
  bool reference_of(int i, int j, double *history) const;
  void order_by_tag(int &i1, int &i2) const;
};

}    // namespace LAMMPS_NS

#endif
