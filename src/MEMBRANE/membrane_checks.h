/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: checks of a deck's set-up that the styles share

   Legal LAMMPS input that gives silently wrong physics with the MEMBRANE
   styles: stopped with an ERROR when it is always wrong, a WARNING (once)
   when it is probably wrong. Documented in doc/design.rst, "Checks".
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_CHECKS_H
#define LMP_MEMBRANE_CHECKS_H

namespace LAMMPS_NS {

class LAMMPS;
class FixBondHistory;
class BondMembraneBeam;
class Pair;

namespace membrane_checks {

  // Called by bond_style membrane/beam at init, after its bond-history fix exists:
  //  - ERROR if a fix integrates atoms that carry beams without rotating their quaternions
  //    (any time-integrating fix but nve/bpm/sphere and move: nve, nve/sphere, nvt/sphere ...);
  //  - before the reference state is taken (at the first force evaluation of this run): WARNING
  //    if that happens at a step > 0 or while atoms carrying beams move (it is then a deformed
  //    state), and a note of every atom's ID;
  //  - once it is taken: WARNING if atom IDs changed since (reset_atoms id: beam ends may swap).
  void check_beams(LAMMPS *lmp, FixBondHistory *history);

  // Moment-of-inertia prefactor c of I = c m r^2 that the time integrator uses for the atoms of
  // the group with bit `groupbit`: 0.5 under fix nve/bpm/sphere disc, 0.4 otherwise (solid
  // spheres). A WARNING if two integrators of the group use different prefactors.
  double inertia_prefactor(LAMMPS *lmp, int groupbit);

  // Called by bond_style membrane/beam at init: WARNING (once; `warned` remembers) if bonds of
  // the types the beam owns (`beam_types`, its setflag) exist while special_bonds lj sets the
  // 1-2 weight to 0 and a pair_style membrane/contact is defined: the contacts of bonded
  // neighbours are then dropped, which a membrane keeps
  // (doc/design.rst, "Bonded neighbours keep their contact").
  void check_bonded_contacts(LAMMPS *lmp, const int *beam_types, bool &warned);

  // The styles by their class, not by their name, so that the accelerated variants
  // (membrane/beam/omp under -sf omp) and the sub-styles of bond_style hybrid and pair_style
  // hybrid, hybrid/overlay, hybrid/scaled count as well: the bond style membrane/beam (or the
  // first one of bond_style hybrid), the first pair style membrane/contact; nullptr if none.
  BondMembraneBeam *find_beam(LAMMPS *lmp);
  Pair *find_contact(LAMMPS *lmp);

}    // namespace membrane_checks
}    // namespace LAMMPS_NS

#endif
