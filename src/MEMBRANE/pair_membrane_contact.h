/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: pair_style membrane/contact
   Frictionless Hooke or Hertz contact between spheres of any radii.
   Physics: membrane_contact_kernel.h;
   documentation: doc/pair_membrane_contact.rst
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(membrane/contact,PairMembraneContact);
// clang-format on
#else

#ifndef LMP_PAIR_MEMBRANE_CONTACT_H
#define LMP_PAIR_MEMBRANE_CONTACT_H

#include "pair.h"

namespace LAMMPS_NS {

class ThrData;

class PairMembraneContact : public Pair {
 public:
  PairMembraneContact(class LAMMPS *);
  ~PairMembraneContact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double atom2cut(int) override;
  double radii2cut(double, double) override;

  // omega = sqrt(2 k_max / m_min) of the stiffest contact the run can reach (0: none); the
  // time step guard of check_timestep() is omega dt <= 1 (collective: every rank calls it);
  // k_max and m_min through the pointers if given
  double stiffest_contact_omega(double *kmax_out = nullptr, double *mmin_out = nullptr);
  // velocity Verlet resolves a contact of frequency omega for omega dt <= this (a WARNING
  // above it, an ERROR above 2: unstable)
  static constexpr double kVerletAccuracyLimit = 1.0;

 protected:
  int **law;            // per type pair: membrane::ContactLaw as int
  double **stiff;       // per type pair: Y (hooke) or E* (hertz)
  double *maxrad;       // per type: largest radius of current (and poured/deposited) atoms
  int check_overlap;    // stop when an overlap exceeds the smaller radius (instability)

  void allocate();
  void check_timestep();
  void eval(int ifrom, int ito, double **f, ThrData *thr);
  virtual void tally_contact(ThrData *thr, int i, int j, int nlocal, int newton_pair, double evdwl,
                             double fpair, double delx, double dely, double delz);
};

}    // namespace LAMMPS_NS

#endif
#endif
