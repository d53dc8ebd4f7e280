/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: pair_style membrane/contact/omp
   membrane/contact with its neighbor-list loop split over OpenMP threads
   (package omp, -sf omp): the same loop (PairMembraneContact::eval), each
   thread on its share of the list, into its own arrays, reduced by the
   OPENMP package. Documentation: doc/pair_membrane_contact.rst
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(membrane/contact/omp,PairMembraneContactOMP);
// clang-format on
#else

#ifndef LMP_PAIR_MEMBRANE_CONTACT_OMP_H
#define LMP_PAIR_MEMBRANE_CONTACT_OMP_H

#include "membrane_thr_omp.h"
#include "pair_membrane_contact.h"

namespace LAMMPS_NS {

class PairMembraneContactOMP : public PairMembraneContact, public MembraneThrOMP {
 public:
  PairMembraneContactOMP(class LAMMPS *);
  void compute(int, int) override;

 protected:
  void tally_contact(ThrData *thr, int i, int j, int nlocal, int newton_pair, double evdwl,
                     double fpair, double delx, double dely, double delz) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
