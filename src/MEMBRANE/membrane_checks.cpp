/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: checks of a deck's set-up that the styles share
   (membrane_checks.h; doc/design.rst, "Checks")
------------------------------------------------------------------------- */

#include "membrane_checks.h"

#include "atom.h"
#include "bond_hybrid.h"
#include "bond_membrane_beam.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_bond_history.h"
#include "fix_membrane_nve.h"
#include "fix_nve_bpm_sphere.h"
#include "fix_store_atom.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair_membrane_contact.h"
#include "update.h"

#include "membrane_kernel_defs.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;

namespace {

// update->whichflag during a run (1) or a minimization (2); 0 for write_data etc.
constexpr int kWhichRun = 1;

// per-atom record of the atom IDs when the beams' reference state was taken: the ID and the
// ID + kRecordMark (a pair that memory left over from a grown array does not make)
const char *const kTagStoreId = "MEMBRANE_BEAM_TAGS";
constexpr int kTagColumns = 2;
constexpr double kRecordMark = 0.5;

// the integrators that rotate atom->quat with omega (fix move: prescribed motion, rotates too)
bool rotates_quaternions(const Fix *fix)
{
  return utils::strmatch(fix->style, "^nve/bpm/sphere") ||
      utils::strmatch(fix->style, "^membrane/nve") || utils::strmatch(fix->style, "^move$");
}

// an atom carries a beam if it has bonded partners (either end, newton_bond on or off)
bool carries_beam(const Atom *atom, int i)
{
  if (atom->nspecial) return atom->nspecial[i][0] > 0;
  return atom->num_bond && atom->num_bond[i] > 0;
}

bigint count_all(LAMMPS *lmp, bigint local)
{
  bigint all = 0;
  MPI_Allreduce(&local, &all, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  return all;
}

void check_integrators(LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  for (const auto &fix : lmp->modify->get_fix_list()) {
    if (!fix->time_integrate || rotates_quaternions(fix)) continue;
    bigint local = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & fix->groupbit) && carries_beam(atom, i)) ++local;
    const bigint n = count_all(lmp, local);
    if (n > 0)
      lmp->error->all(FLERR,
                      "Bond style membrane/beam: fix {} (style {}) integrates {} atoms that carry "
                      "beams without rotating their quaternions, so the beams would see no "
                      "rotation; integrate them with fix nve/bpm/sphere",
                      fix->id, fix->style, n);
  }
}

// the record of atom IDs; created (empty) if there is none, also when read from a restart file
FixStoreAtom *tag_store(LAMMPS *lmp, bool &fresh)
{
  auto *store = dynamic_cast<FixStoreAtom *>(lmp->modify->get_fix_by_id(kTagStoreId));
  fresh = false;
  if (!store) {
    store = dynamic_cast<FixStoreAtom *>(
        lmp->modify->add_fix(fmt::format("{} all STORE/ATOM {} 0 0 1", kTagStoreId, kTagColumns)));
    fresh = !store->restart_reset;
    store->restart_reset = 0;
  }
  return store;
}

void record_tags(LAMMPS *lmp, FixStoreAtom *store)
{
  Atom *atom = lmp->atom;
  double **a = store->astore;
  for (int i = 0; i < atom->nlocal; i++) {
    a[i][0] = static_cast<double>(atom->tag[i]);
    a[i][1] = a[i][0] + kRecordMark;
  }
}

void warn_reference(LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  bigint moving = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!carries_beam(atom, i)) continue;
    const double *v = atom->v[i];
    const double *w = atom->omega ? atom->omega[i] : nullptr;
    const double vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    const double ww = w ? w[0] * w[0] + w[1] * w[1] + w[2] * w[2] : 0.0;
    if (vv > 0.0 || ww > 0.0) ++moving;
  }
  moving = count_all(lmp, moving);
  if (lmp->comm->me != 0) return;
  const bigint step = lmp->update->ntimestep;
  if (step > 0)
    lmp->error->warning(FLERR,
                        "Bond style membrane/beam takes the beams' reference state at step {}, "
                        "not 0: the beams are at rest in the current shape, which is the "
                        "undeformed one only if nothing deformed the sheet before (e.g. after "
                        "read_data of a crumpled state it is the crumpled one)",
                        step);
  if (moving > 0)
    lmp->error->warning(FLERR,
                        "Bond style membrane/beam takes the beams' reference state while {} atoms "
                        "carrying beams move (non-zero v or omega): the reference is the current "
                        "shape, e.g. a deformed state read by read_data; zero the velocities or "
                        "take the reference on the undeformed sheet",
                        moving);
}

void warn_renumbered(LAMMPS *lmp, FixStoreAtom *store)
{
  Atom *atom = lmp->atom;
  double **a = store->astore;
  bigint changed = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const bool recorded = a[i][0] > 0.0 && a[i][1] == a[i][0] + kRecordMark;
    if (recorded && carries_beam(atom, i) && a[i][0] != static_cast<double>(atom->tag[i]))
      ++changed;
  }
  changed = count_all(lmp, changed);
  if (changed == 0) return;
  if (lmp->comm->me == 0)
    lmp->error->warning(FLERR,
                        "Bond style membrane/beam: {} atoms carrying beams have other IDs than "
                        "when the beams' reference state was taken (reset_atoms id?); end 1 of a "
                        "beam is its atom with the smaller ID, so a beam whose ends changed order "
                        "applies each end's reference frame to the other end; renumber before "
                        "the first run",
                        changed);
  record_tags(lmp, store);    // warn once per renumbering
}

// FixNVEBPMSphere keeps its prefactor protected; a derived class may name it
struct InertiaOf : FixNVEBPMSphere {
  static double of(FixNVEBPMSphere *fix) { return fix->*(&InertiaOf::inertia); }
};

}    // namespace

/* ---------------------------------------------------------------------- */

void membrane_checks::check_beams(LAMMPS *lmp, FixBondHistory *history)
{
  const int which = lmp->update->whichflag;
  if (which == kWhichRun) check_integrators(lmp);
  if (!history) return;

  // the record exists from the first init on, also one without a run (reset_atoms id and
  // write_data call init): that init is the last chance to read it from a restart file
  bool fresh = false;
  FixStoreAtom *store = tag_store(lmp, fresh);
  if (!history->stored_flag) {
    if (which == 0) return;    // no force evaluation: the reference is not taken yet
    warn_reference(lmp);
    record_tags(lmp, store);
  } else if (fresh) {
    record_tags(lmp, store);    // the IDs now are the best knowledge (e.g. an older restart file)
  } else {
    warn_renumbered(lmp, store);
  }
}

double membrane_checks::inertia_prefactor(LAMMPS *lmp, int groupbit)
{
  Atom *atom = lmp->atom;
  double factor = membrane::kSolidSphereInertia;
  bool found = false;
  for (const auto &fix : lmp->modify->get_fix_list()) {
    double c = 0.0;
    if (auto *nve = dynamic_cast<FixNVEBPMSphere *>(fix))
      c = InertiaOf::of(nve);
    else if (auto *mnve = dynamic_cast<FixMembraneNVE *>(fix))
      c = mnve->inertia_prefactor();
    else
      continue;
    bigint local = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & fix->groupbit)) ++local;
    if (count_all(lmp, local) == 0) continue;
    if (found && c != factor && lmp->comm->me == 0)
      lmp->error->warning(FLERR,
                          "Two integrators (fix nve/bpm/sphere or membrane/nve) of one group use "
                          "moments of inertia {} m r^2 "
                          "and {} m r^2; fix membrane/damping tallies with {} m r^2",
                          factor, c, factor);
    if (!found) factor = c;
    found = true;
  }
  return factor;
}

void membrane_checks::check_bonded_contacts(LAMMPS *lmp, const int *beam_types, bool &warned)
{
  Force *force = lmp->force;
  if (warned || force->special_lj[1] != 0.0 || !find_contact(lmp)) return;
  Atom *atom = lmp->atom;
  bigint local = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type > 0 && beam_types[type]) ++local;
    }
  warned = count_all(lmp, local) > 0;    // the same on every rank
  if (warned && lmp->comm->me == 0)
    lmp->error->warning(FLERR,
                        "Bond style membrane/beam with special_bonds lj weight 0 for bonded "
                        "neighbours (LAMMPS's default): pair style membrane/contact drops the "
                        "contacts of every beam's two spheres, which a membrane keeps (their "
                        "sphere contact acts beside the beam); use special_bonds lj 1 1 1 "
                        "(potentials/paper.membrane sets it)");
}

BondMembraneBeam *membrane_checks::find_beam(LAMMPS *lmp)
{
  Bond *bond = lmp->force->bond;
  if (auto *beam = dynamic_cast<BondMembraneBeam *>(bond)) return beam;
  if (auto *hybrid = dynamic_cast<BondHybrid *>(bond))
    for (int m = 0; m < hybrid->nstyles; m++)
      if (auto *beam = dynamic_cast<BondMembraneBeam *>(hybrid->styles[m])) return beam;
  return nullptr;
}

Pair *membrane_checks::find_contact(LAMMPS *lmp)
{
  Force *force = lmp->force;
  if (dynamic_cast<PairMembraneContact *>(force->pair)) return force->pair;
  // the first sub-style of a hybrid pair style whose keyword starts membrane/contact
  Pair *sub = force->pair_match("^membrane/contact", 0, 1);
  return dynamic_cast<PairMembraneContact *>(sub) ? sub : nullptr;
}
