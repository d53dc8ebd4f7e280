/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: membrane/sheet command

   LAMMPS glue for membrane_lattice_kernel.h: every rank builds the same
   lattice, creates the atoms whose centres lie in its sub-domain (as
   create_atoms single does), numbers them from the lattice (IDs do not
   depend on the processor count), bonds nearest neighbours (stored as
   create_bonds does for newton_bond on/off) and rebuilds the special lists.
------------------------------------------------------------------------- */

#include "membrane_sheet.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "special.h"

#include "membrane_lattice_kernel.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
constexpr double kDefaultSpacing = 1.0;
constexpr double kDefaultMass = 1.0;
// a sheet thinner than this fraction of the sphere diameter is flat for neighbor binning: LAMMPS
// stops ("box size << cutoff") when a shrink-wrapped box is thinner than 1/100 of a bin, and a
// bin is at least half the contact cutoff d
constexpr double kFlatFraction = 0.02;
// Domain::boundary code of a shrink-wrapped side without a minimum (boundary s)
constexpr int kBoundaryShrink = 2;
}    // namespace

/* ---------------------------------------------------------------------- */

struct MembraneSheet::Args {
  int atype = 0, btype = 0;
  membrane::SheetShape shape = membrane::SheetShape::square;
  double size = 0.0;             // side W (square) or radius R (disc)
  double a = kDefaultSpacing;    // lattice spacing
  double d = -1.0;               // sphere diameter (default: a)
  double m = kDefaultMass;       // sphere mass, from density or mass
  double amplitude = 0.0;        // z noise amplitude
  int seed = 0;
  double center[3] = {0.0, 0.0, 0.0};
};

/* ---------------------------------------------------------------------- */

void MembraneSheet::command(int narg, char **arg)
{
  check_system();
  const Args args = parse(narg, arg);

  // the lattice, identical on every rank
  const membrane::SheetLattice sheet = args.shape == membrane::SheetShape::square
      ? membrane::SheetLattice::square(args.size, args.a)
      : membrane::SheetLattice::disc(args.size, args.a);
  const std::vector<double> xyz = positions(args, sheet);
  warn_if_flat(args, xyz);
  check_bond_room(sheet);

  // atom IDs follow the lattice, after the largest ID in use
  const tagint tag_offset = first_free_tag(sheet.size());
  const bigint natoms_previous = atom->natoms;
  const bigint nbonds_previous = atom->nbonds;
  const std::vector<int> local = create_sheet_atoms(args, xyz, tag_offset);
  create_sheet_bonds(args, sheet, local, tag_offset);

  Special special(lmp);
  special.build();
  report(args, natoms_previous, nbonds_previous);
}

/* ----------------------------------------------------------------------
   the box and the atom style the command needs
------------------------------------------------------------------------- */

void MembraneSheet::check_system()
{
  if (domain->box_exist == 0)
    error->all(FLERR, "membrane/sheet command before simulation box is defined");
  if (modify->nfix_restart_peratom)
    error->all(FLERR, "Cannot use membrane/sheet after reading restart file with per-atom info");
  if (domain->dimension != 3) error->all(FLERR, "membrane/sheet requires a 3d simulation");
  if (domain->triclinic) error->all(FLERR, "membrane/sheet does not support triclinic boxes");
  if (atom->molecular != Atom::MOLECULAR || !atom->radius_flag || !atom->rmass_flag ||
      !atom->quat_flag || !atom->omega_flag)
    error->all(FLERR,
               "membrane/sheet requires atom_style bpm/sphere (bonds, radius, mass, quaternion, "
               "omega), not atom_style {}",
               atom->atom_style);
  if (!atom->tag_enable) error->all(FLERR, "membrane/sheet requires atom IDs (atom_modify id yes)");
}

/* ----------------------------------------------------------------------
   parse the arguments: types, then keywords; the checks across keywords
------------------------------------------------------------------------- */

MembraneSheet::Args MembraneSheet::parse(int narg, char **arg)
{
  if (narg < 2) utils::missing_cmd_args(FLERR, "membrane/sheet", error);
  Args args;
  args.atype = utils::expand_type_int(FLERR, arg[0], Atom::ATOM, lmp);
  args.btype = utils::expand_type_int(FLERR, arg[1], Atom::BOND, lmp);
  if (args.atype <= 0 || args.atype > atom->ntypes)
    error->all(FLERR, "membrane/sheet atom type {} is out of range (1-{})", args.atype,
               atom->ntypes);
  if (args.btype <= 0 || args.btype > atom->nbondtypes)
    error->all(FLERR, "membrane/sheet bond type {} is out of range (1-{})", args.btype,
               atom->nbondtypes);

  bool have_shape = false;
  double rho = -1.0, mass = -1.0;
  for (int k = 0; k < 3; ++k) args.center[k] = 0.5 * (domain->boxlo[k] + domain->boxhi[k]);

  int iarg = 2;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "shape") {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "membrane/sheet shape", error);
      const std::string kind = arg[iarg + 1];
      if (kind == "square")
        args.shape = membrane::SheetShape::square;
      else if (kind == "disc")
        args.shape = membrane::SheetShape::disc;
      else
        error->all(FLERR, "membrane/sheet shape must be square or disc, not {}", kind);
      args.size = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      have_shape = true;
      iarg += 3;
    } else if (key == "spacing") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "membrane/sheet spacing", error);
      args.a = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "diameter") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "membrane/sheet diameter", error);
      args.d = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (args.d <= 0.0) error->all(FLERR, "membrane/sheet diameter must be > 0, got {}", args.d);
      iarg += 2;
    } else if (key == "density") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "membrane/sheet density", error);
      rho = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (rho <= 0.0) error->all(FLERR, "membrane/sheet density must be > 0, got {}", rho);
      iarg += 2;
    } else if (key == "mass") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "membrane/sheet mass", error);
      mass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (mass <= 0.0) error->all(FLERR, "membrane/sheet mass must be > 0, got {}", mass);
      iarg += 2;
    } else if (key == "noise") {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "membrane/sheet noise", error);
      args.amplitude = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (strcmp(arg[iarg + 2], "seed") != 0)
        error->all(FLERR, "membrane/sheet noise expects 'noise A seed S', got '{} {}'",
                   arg[iarg + 1], arg[iarg + 2]);
      args.seed = utils::inumeric(FLERR, arg[iarg + 3], false, lmp);
      if (args.amplitude < 0.0)
        error->all(FLERR, "membrane/sheet noise amplitude must be >= 0, got {}", args.amplitude);
      if (args.seed <= 0)
        error->all(FLERR, "membrane/sheet noise seed must be > 0, got {}", args.seed);
      iarg += 4;
    } else if (key == "center") {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "membrane/sheet center", error);
      for (int k = 0; k < 3; ++k)
        args.center[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      iarg += 4;
    } else
      error->all(FLERR, "Unknown membrane/sheet keyword: {}", key);
  }

  const bool square = args.shape == membrane::SheetShape::square;
  if (!have_shape)
    error->all(FLERR, "membrane/sheet requires the keyword 'shape square W' or 'shape disc R'");
  if (args.a <= 0.0) error->all(FLERR, "membrane/sheet spacing must be > 0, got {}", args.a);
  if (args.size <= 0.0)
    error->all(FLERR, "membrane/sheet {} {} must be > 0, got {}", square ? "square" : "disc",
               square ? "side W" : "radius R", args.size);
  if (square && membrane::square_sites_per_row(args.size, args.a) < 1)
    error->all(FLERR, "membrane/sheet square side W = {} must be >= the spacing {}", args.size,
               args.a);
  if (rho > 0.0 && mass > 0.0)
    error->all(FLERR, "membrane/sheet takes either density or mass, not both");
  if (args.d < 0.0) args.d = args.a;
  if (rho > 0.0)
    args.m = membrane::sphere_mass(rho, args.d);
  else if (mass > 0.0)
    args.m = mass;
  return args;
}

/* ----------------------------------------------------------------------
   the sites' positions (3 per site, in lattice order), all inside the box
------------------------------------------------------------------------- */

std::vector<double> MembraneSheet::positions(const Args &args, const membrane::SheetLattice &sheet)
{
  std::vector<double> xyz(3 * static_cast<size_t>(sheet.size()));
  for (const auto &row : sheet.rows())
    for (long i = row.imin; i <= row.imax; ++i) {
      const long k = sheet.index(i, row.j);
      double xy[2];
      sheet.position(i, row.j, xy);
      double *x = &xyz[3 * k];
      x[0] = args.center[0] + xy[0];
      x[1] = args.center[1] + xy[1];
      x[2] = args.center[2] +
          membrane::sheet_noise(args.amplitude, static_cast<std::uint64_t>(args.seed),
                                static_cast<std::uint64_t>(k));
      for (int dim = 0; dim < 3; ++dim)
        if (!(x[dim] >= domain->boxlo[dim] && x[dim] < domain->boxhi[dim]))
          error->all(FLERR,
                     "membrane/sheet: the sheet extends outside the simulation box (site {} at "
                     "({}, {}, {}), box {} to {} along {})",
                     k + 1, x[0], x[1], x[2], domain->boxlo[dim], domain->boxhi[dim], "xyz"[dim]);
    }
  return xyz;
}

/* ----------------------------------------------------------------------
   a flat sheet in a box that shrink-wraps along z (boundary s) leaves the box no thickness
------------------------------------------------------------------------- */

void MembraneSheet::warn_if_flat(const Args &args, const std::vector<double> &xyz)
{
  double zlo = 0.0, zhi = 0.0;
  for (size_t k = 0; 3 * k < xyz.size(); ++k) {
    const double z = xyz[3 * k + 2];
    zlo = k == 0 ? z : std::min(zlo, z);
    zhi = k == 0 ? z : std::max(zhi, z);
  }
  const bool shrink_z = domain->boundary[2][0] == kBoundaryShrink ||
      domain->boundary[2][1] == kBoundaryShrink;
  if (shrink_z && zhi - zlo < kFlatFraction * args.d && comm->me == 0)
    error->warning(FLERR,
                   "membrane/sheet: the sheet is flat (thickness {:.3g} along z) and the box "
                   "shrink-wraps along z (boundary s): the box loses its thickness and the first "
                   "run stops with 'Cannot use neighbor bins - box size << cutoff'; add "
                   "'noise A seed S' (e.g. noise 0.1 seed 4928) or use boundary s s m with a "
                   "thin initial box",
                   zhi - zlo);
}

/* ----------------------------------------------------------------------
   room for the bonds: stored once (on the lower ID) with newton_bond on, twice off
------------------------------------------------------------------------- */

void MembraneSheet::check_bond_room(const membrane::SheetLattice &sheet)
{
  std::vector<int> stored(static_cast<size_t>(sheet.size()), 0);
  for (const auto &b : sheet.bonds()) {
    ++stored[b.first];
    if (!force->newton_bond) ++stored[b.second];
  }
  int need = 0;
  for (int n : stored) need = std::max(need, n);
  if (need > atom->bond_per_atom)
    error->all(FLERR,
               "membrane/sheet needs room for {} bonds per atom (newton_bond {}), the box has {}: "
               "use create_box ... extra/bond/per/atom {} extra/special/per/atom N",
               need, force->newton_bond ? "on" : "off", atom->bond_per_atom,
               membrane::kLatticeCoordination);
}

/* ----------------------------------------------------------------------
   the largest atom ID in use; the sheet's nsites IDs follow it
------------------------------------------------------------------------- */

tagint MembraneSheet::first_free_tag(long nsites)
{
  tagint maxtag = 0;
  for (int i = 0; i < atom->nlocal; ++i) maxtag = std::max(maxtag, atom->tag[i]);
  tagint maxtag_all = 0;
  MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (static_cast<double>(maxtag_all) + static_cast<double>(nsites) >=
      static_cast<double>(MAXTAGINT))
    error->all(FLERR, "membrane/sheet: new atom IDs would exceed the largest atom ID");
  return maxtag_all;
}

/* ----------------------------------------------------------------------
   create the atoms of my sub-domain (same logic as create_atoms single), site k with ID
   tag_offset + 1 + k; returns the local index of every site (-1: another rank's)
------------------------------------------------------------------------- */

std::vector<int> MembraneSheet::create_sheet_atoms(const Args &args, const std::vector<double> &xyz,
                                                   tagint tag_offset)
{
  if (atom->map_style != Atom::MAP_NONE) atom->map_clear();
  atom->nghost = 0;
  atom->avec->clear_bonus();

  const long nsites = static_cast<long>(xyz.size() / 3);
  const bigint natoms_previous = atom->natoms;
  const int nlocal_previous = atom->nlocal;
  const double *sublo = domain->sublo, *subhi = domain->subhi;
  std::vector<int> local(static_cast<size_t>(nsites), -1);
  for (long k = 0; k < nsites; ++k) {
    double x[3] = {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]};
    if (x[0] >= sublo[0] && x[0] < subhi[0] && x[1] >= sublo[1] && x[1] < subhi[1] &&
        x[2] >= sublo[2] && x[2] < subhi[2]) {
      atom->avec->create_atom(args.atype, x);
      const int n = atom->nlocal - 1;
      atom->tag[n] = tag_offset + 1 + k;
      atom->radius[n] = 0.5 * args.d;    // radius of a sphere of diameter d
      atom->rmass[n] = args.m;
      atom->quat[n][0] = 1.0;
      atom->quat[n][1] = atom->quat[n][2] = atom->quat[n][3] = 0.0;
      atom->omega[n][0] = atom->omega[n][1] = atom->omega[n][2] = 0.0;
      atom->v[n][0] = atom->v[n][1] = atom->v[n][2] = 0.0;
      if (atom->molecule_flag) atom->molecule[n] = 0;
      local[k] = n;
    }
  }

  atom->data_fix_compute_variable(nlocal_previous, atom->nlocal);

  const bigint nblocal = atom->nlocal;
  MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (atom->natoms - natoms_previous != nsites)
    error->all(FLERR,
               "membrane/sheet created {} atoms instead of {} (sites lost between "
               "sub-domains)",
               atom->natoms - natoms_previous, nsites);
  atom->tag_check();
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
  return local;
}

/* ----------------------------------------------------------------------
   bonds, as create_bonds stores them
------------------------------------------------------------------------- */

void MembraneSheet::create_sheet_bonds(const Args &args, const membrane::SheetLattice &sheet,
                                       const std::vector<int> &local, tagint tag_offset)
{
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  bigint nstored = 0;
  auto add_bond = [&](int i, tagint partner) {
    if (num_bond[i] == atom->bond_per_atom)
      error->one(FLERR, "New bond exceeded bonds per atom limit of {} in membrane/sheet",
                 atom->bond_per_atom);
    bond_type[i][num_bond[i]] = args.btype;
    bond_atom[i][num_bond[i]] = partner;
    num_bond[i]++;
    ++nstored;
  };
  for (const auto &[k1, k2] : sheet.bonds()) {
    if (local[k1] >= 0) add_bond(local[k1], tag_offset + 1 + k2);
    if (!force->newton_bond && local[k2] >= 0) add_bond(local[k2], tag_offset + 1 + k1);
  }
  bigint nstored_all = 0;
  MPI_Allreduce(&nstored, &nstored_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  atom->nbonds += force->newton_bond ? nstored_all : nstored_all / 2;
}

/* ---------------------------------------------------------------------- */

void MembraneSheet::report(const Args &args, bigint natoms_previous, bigint nbonds_previous)
{
  if (comm->me != 0) return;
  if (args.shape == membrane::SheetShape::square)
    utils::logmesg(lmp,
                   "Created {} atoms and {} bonds in a square membrane sheet ({} x {} sites, "
                   "side {}, spacing {})\n",
                   atom->natoms - natoms_previous, atom->nbonds - nbonds_previous,
                   membrane::square_sites_per_row(args.size, args.a),
                   membrane::square_rows(args.size, args.a), args.size, args.a);
  else
    utils::logmesg(lmp,
                   "Created {} atoms and {} bonds in a disc membrane sheet (radius {}, "
                   "spacing {})\n",
                   atom->natoms - natoms_previous, atom->nbonds - nbonds_previous, args.size,
                   args.a);
}
