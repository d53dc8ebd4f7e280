/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: compute membrane/bending

   LAMMPS glue for membrane_bending_kernel.h. The reference lattice is the
   positions when the compute is defined; at the first setup each atom of the
   group pairs its bonded partners (atom->special 1-2 list) whose reference
   bond vectors are antiparallel. The partner tags live in an internal fix
   STORE/ATOM, so they migrate with the atoms and are kept in restart files.
   p of Eq. (1) is then evaluated from the current partner positions.
------------------------------------------------------------------------- */

#include "compute_membrane_bending.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_membrane_box.h"
#include "fix_store_atom.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "membrane_bending_kernel.h"

#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
constexpr double kDefaultThreshold = 0.6;    // Fig. 3A of the paper shows p < 0.6
// columns of the per-atom store
constexpr int kRefColumn = 0;                                                   // x_ref (3)
constexpr int kPairColumn = 3;                                                  // tags n, m (6)
constexpr int kStateColumn = kPairColumn + 2 * membrane::kLatticeDirections;    // npairs
constexpr int kStoreColumns = kStateColumn + 1;
constexpr double kPairsNotFound = -1.0;
// most bonded partners one atom may have when pairs are searched
constexpr int kMaxPartners = 64;
// an interior site of a triangular lattice has 6 bonded partners in 3 opposite pairs; when more
// than this fraction of them find fewer pairs in the reference, the reference was not flat
constexpr int kInteriorPartners = 6;
constexpr double kIncompleteFraction = 0.01;
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeMembraneBending::ComputeMembraneBending(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), threshold(kDefaultThreshold), min_pairs(1), bulk(-1.0),
    id_box(nullptr), box(nullptr), id_fix(nullptr), fix(nullptr), nmax(0),
    bending(nullptr), summary{0.0, 0.0, 0.0, 0.0}
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "threshold") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Compute membrane/bending threshold needs a value");
      threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "sites") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Compute membrane/bending sites needs a value: all, interior or bulk D");
      bulk = -1.0;
      if (strcmp(arg[iarg + 1], "all") == 0)
        min_pairs = 1;
      else if (strcmp(arg[iarg + 1], "interior") == 0)
        min_pairs = membrane::kLatticeDirections;    // a full lattice site: three pairs
      else if (strcmp(arg[iarg + 1], "bulk") == 0) {
        if (iarg + 3 > narg)
          error->all(FLERR,
                     "Compute membrane/bending sites bulk needs a distance D: the sites at "
                     "least D from every wall of fix membrane/box, e.g. sites bulk 2.0");
        min_pairs = 1;
        bulk = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (bulk < 0.0)
          error->all(FLERR,
                     "Compute membrane/bending sites bulk distance {} must be >= 0 (a distance "
                     "from the walls, distance units)",
                     bulk);
        iarg++;
      } else
        error->all(FLERR, "Compute membrane/bending sites must be all, interior or bulk D, not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "box") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Compute membrane/bending box needs the ID of a fix membrane/box");
      delete[] id_box;
      id_box = utils::strdup(arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown compute membrane/bending keyword: {}", arg[iarg]);
  }
  if (atom->molecular == Atom::ATOMIC || !atom->nspecial)
    error->all(FLERR,
               "Compute membrane/bending requires bonded atoms (a molecular atom style, e.g. "
               "bpm/sphere)");

  if (id_box && bulk < 0.0)
    error->all(FLERR,
               "Compute membrane/bending box {} is only used with sites bulk D: add sites bulk "
               "D or remove the box keyword",
               id_box);

  peratom_flag = 1;
  size_peratom_cols = 0;
  vector_flag = 1;
  size_vector = kSummarySize;
  extvector = 0;
  vector = summary;

  // reference positions (unwrapped, communicated to ghosts so that partners' reference
  // bond vectors are known at setup), pair tags and pair count, kept in restart files;
  // on every atom, since partners of group atoms may be outside the group
  id_fix = utils::strdup(std::string(id) + "_MEMBRANE_BENDING_STORE");
  fix = dynamic_cast<FixStoreAtom *>(
      modify->add_fix(fmt::format("{} all STORE/ATOM {} 0 1 1", id_fix, kStoreColumns)));

  if (fix->restart_reset) {
    fix->restart_reset = 0;    // reference and pairs read from the restart file
  } else {
    double **store = fix->astore;
    double **x = atom->x;
    imageint *image = atom->image;
    for (int i = 0; i < atom->nlocal; i++) {
      domain->unmap(x[i], image[i], &store[i][kRefColumn]);
      for (int k = kPairColumn; k < kStateColumn; k++) store[i][k] = 0.0;
      store[i][kStateColumn] = kPairsNotFound;
    }
  }
}

ComputeMembraneBending::~ComputeMembraneBending()
{
  if (modify->nfix) modify->delete_fix(id_fix);
  delete[] id_fix;
  delete[] id_box;
  memory->destroy(bending);
}

void ComputeMembraneBending::init()
{
  fix = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(id_fix));
  if (!fix) error->all(FLERR, "Could not find compute membrane/bending fix with ID {}", id_fix);
  if (bulk >= 0.0) find_box();
}

// sites bulk D: the fix membrane/box whose walls the distances are measured to (keyword box,
// or the only one defined)
void ComputeMembraneBending::find_box()
{
  if (id_box) {
    box = dynamic_cast<FixMembraneBox *>(modify->get_fix_by_id(id_box));
    if (!box)
      error->all(FLERR,
                 "Compute membrane/bending box {}: no fix membrane/box with this ID (sites bulk "
                 "measures the distance to its walls)",
                 id_box);
    return;
  }
  std::vector<FixMembraneBox *> boxes;
  for (auto *f : modify->get_fix_list())
    if (auto *b = dynamic_cast<FixMembraneBox *>(f)) boxes.push_back(b);
  if (boxes.empty())
    error->all(FLERR,
               "Compute membrane/bending {} with sites bulk needs a fix membrane/box (the walls "
               "it measures the distance to): define one, or use sites all or interior",
               id);
  if (boxes.size() > 1)
    error->all(FLERR,
               "Compute membrane/bending {} with sites bulk: {} fixes membrane/box are defined; "
               "name the one whose walls count with the keyword box ID",
               id, boxes.size());
  box = boxes.front();
}

// whether local atom i is one of the sites of the global values (keyword sites)
bool ComputeMembraneBending::counted(int i) const
{
  if (!(atom->mask[i] & groupbit) || fix->astore[i][kStateColumn] < min_pairs) return false;
  if (bulk < 0.0) return true;
  double distance = 0.0;
  if (!box->wall_distance(atom->x[i], distance))
    error->one(FLERR,
               "Compute membrane/bending {} with sites bulk used before fix membrane/box {} "
               "placed its walls: run 0 first",
               id, box->id);
  return distance >= bulk;
}

/* ----------------------------------------------------------------------
   setup: ghosts and the atom map are current; pair the partners of every
   group atom that has not been paired yet (all of them at the first run)
------------------------------------------------------------------------- */

void ComputeMembraneBending::setup()
{
  double interior[3] = {0.0, 0.0, 0.0}, interior_all[3];    // sites, incomplete, sum of p_ref
  find_pairs(interior);
  MPI_Allreduce(interior, interior_all, 3, MPI_DOUBLE, MPI_SUM, world);
  if (interior_all[0] > 0.0 && interior_all[1] > kIncompleteFraction * interior_all[0] &&
      comm->me == 0)
    error->warning(FLERR,
                   "Compute membrane/bending {}: the reference lattice (the positions when the "
                   "compute was defined) is not a flat sheet: {} of {} interior sites found fewer "
                   "than 3 pairs of opposite bonds (mean p of the reference {:.3g}); p is "
                   "measured against this shape with these pairs: define the compute on the flat "
                   "sheet, before it deforms",
                   id, static_cast<bigint>(interior_all[1]), static_cast<bigint>(interior_all[0]),
                   interior_all[2] / interior_all[0]);

  double **store = fix->astore;
  int *mask = atom->mask;
  // bonded atoms, atoms with a pair, atoms in the global values (sites)
  double local[3] = {0.0, 0.0, 0.0}, total[3];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (atom->nspecial[i][0] > 0) local[0] += 1.0;
    if (store[i][kStateColumn] > 0.0) local[1] += 1.0;
    if (store[i][kStateColumn] >= min_pairs) local[2] += 1.0;
  }
  MPI_Allreduce(local, total, 3, MPI_DOUBLE, MPI_SUM, world);
  if (total[0] == 0.0)
    error->all(FLERR, "Compute membrane/bending group {} has no bonded atoms",
               group->names[igroup]);
  if (total[1] == 0.0)
    error->all(FLERR,
               "Compute membrane/bending found no pair of opposite bonds in group {} (needs a "
               "bonded triangular lattice)",
               group->names[igroup]);
  if (total[2] == 0.0)
    error->all(FLERR,
               "Compute membrane/bending {} with sites interior: group {} has no interior site "
               "(three pairs of opposite bonds, six bonded partners on the lattice); use sites "
               "all",
               id, group->names[igroup]);
}

/* ----------------------------------------------------------------------
   pairs of every group atom not paired yet; interior[0..2] += the number of
   interior sites paired now, those with fewer than 3 pairs, and their p in
   the reference lattice (missing pairs counted as 0)
------------------------------------------------------------------------- */

void ComputeMembraneBending::find_pairs(double *interior)
{
  double **store = fix->astore;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  double d[kMaxPartners][3];
  tagint partners[kMaxPartners];
  int pairs[membrane::kLatticeDirections][2];

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || store[i][kStateColumn] != kPairsNotFound) continue;
    const int nbond = atom->nspecial[i][0];
    if (nbond > kMaxPartners)
      error->one(FLERR, "Compute membrane/bending: atom {} has {} bonded partners, more than {}",
                 tag[i], nbond, kMaxPartners);
    for (int b = 0; b < nbond; b++) {
      partners[b] = atom->special[i][b];
      const int j = partner(i, partners[b]);
      // reference bond vector x_ref,j - x_ref,i: both unwrapped, no image needed
      for (int k = 0; k < 3; k++) d[b][k] = store[j][kRefColumn + k] - store[i][kRefColumn + k];
    }
    const int npairs = membrane::find_opposite_pairs(nbond, d, pairs);
    for (int p = 0; p < membrane::kLatticeDirections; p++) {
      store[i][kPairColumn + 2 * p] = p < npairs ? static_cast<double>(partners[pairs[p][0]]) : 0;
      store[i][kPairColumn + 2 * p + 1] = p < npairs ? static_cast<double>(partners[pairs[p][1]])
                                                     : 0;
    }
    store[i][kStateColumn] = npairs;
    if (nbond != kInteriorPartners) continue;
    double p_ref = 0.0;
    for (int p = 0; p < npairs; p++)
      p_ref += membrane::pair_alignment(d[pairs[p][0]], d[pairs[p][1]]);
    interior[0] += 1.0;
    if (npairs < membrane::kLatticeDirections) interior[1] += 1.0;
    interior[2] += p_ref / membrane::kLatticeDirections;
  }
}

// local index of the partner with `tag` of local atom i, nearest image of i
int ComputeMembraneBending::partner(int i, tagint tag) const
{
  const int j = atom->map(tag);
  if (j < 0)
    error->one(FLERR,
               "Compute membrane/bending: bonded partner {} of atom {} is missing on this "
               "processor (bond longer than the ghost cutoff?)",
               tag, atom->tag[i]);
  return domain->closest_image(i, j);
}

/* ---------------------------------------------------------------------- */

void ComputeMembraneBending::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(bending);
    nmax = atom->nmax;
    memory->create(bending, nmax, "membrane/bending:bending");
    vector_atom = bending;
  }

  double **store = fix->astore;
  double **x = atom->x;
  int *mask = atom->mask;
  double dn[membrane::kLatticeDirections][3], dm[membrane::kLatticeDirections][3];

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) {
      bending[i] = 0.0;
      continue;
    }
    if (store[i][kStateColumn] == kPairsNotFound)
      error->one(FLERR,
                 "Compute membrane/bending used before a run set it up (atom {} has no pairs "
                 "yet): run 0 first",
                 atom->tag[i]);
    const int npairs = static_cast<int>(store[i][kStateColumn]);
    for (int p = 0; p < npairs; p++) {
      const int n = partner(i, static_cast<tagint>(store[i][kPairColumn + 2 * p]));
      const int m = partner(i, static_cast<tagint>(store[i][kPairColumn + 2 * p + 1]));
      for (int k = 0; k < 3; k++) {
        dn[p][k] = x[n][k] - x[i][k];
        dm[p][k] = x[m][k] - x[i][k];
      }
    }
    bending[i] = membrane::local_bending(dn, dm, npairs);    // Eq. (1)
  }
}

/* ----------------------------------------------------------------------
   [1] mean p, [2] min p, [3] fraction with p < threshold, [4] the number
   of sites they are taken over: the group atoms with at least min_pairs
   pairs (sites all and bulk: one; interior: three), with sites bulk D only
   those at least D from every wall of the fix membrane/box at this step
------------------------------------------------------------------------- */

void ComputeMembraneBending::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (invoked_peratom != update->ntimestep) compute_peratom();

  membrane::BendingSummary mine;
  for (int i = 0; i < atom->nlocal; i++)
    if (counted(i)) mine.add(bending[i], threshold);

  double sums[3] = {mine.sum, mine.count, mine.below}, total[3];
  MPI_Allreduce(sums, total, 3, MPI_DOUBLE, MPI_SUM, world);
  membrane::BendingSummary all;
  all.sum = total[0];
  all.count = total[1];
  all.below = total[2];
  MPI_Allreduce(&mine.min, &all.min, 1, MPI_DOUBLE, MPI_MIN, world);

  summary[0] = all.mean();
  summary[1] = all.minimum();
  summary[2] = all.fraction_below();
  summary[3] = all.count;
}

double ComputeMembraneBending::memory_usage()
{
  return static_cast<double>(nmax) * sizeof(double);
}
