/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: compute membrane/wrinkle

   LAMMPS glue for membrane_wrinkle_kernel.h. The reference is the unwrapped
   positions when the compute is defined (internal fix STORE/ATOM, kept in
   restart files); the reference plane is xy with normal z (keyword plane:
   xz with normal y, yz with normal x). Heights h_i = (x_i - x_ref,i) . n are
   binned by the reference in-plane coordinates onto the grid, summed over
   the ranks, and every rank transforms the same grid.
------------------------------------------------------------------------- */

#include "compute_membrane_wrinkle.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_atom.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "membrane_wrinkle_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
constexpr int kDefaultGrid = 64;
constexpr int kArrayColumns = 4;    // kx, ky, wavelength, power
constexpr int kVectorSize = 7;
enum Output { kLambda, kAmplitude, kRatio, kExtentX, kExtentY, kPeriodX, kPeriodY };
constexpr const char *kAxisNames = "xyz";
// the sheet is not in the plane when the spread of its reference along the normal exceeds the
// spread along an in-plane axis and this fraction of the larger in-plane spread (a flat chain
// along x with out-of-plane noise is in plane xy: its spread along z is below it)
constexpr double kPlaneSpreadFraction = 0.1;
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeMembraneWrinkle::ComputeMembraneWrinkle(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), axis(Axis::first), plane{0, 1},
    normal(2), ngrid{kDefaultGrid, kDefaultGrid}, nfft{1, 1}, ref_lo{0.0, 0.0}, ref_hi{0.0, 0.0},
    period{0.0, 0.0}, id_fix(nullptr), fix(nullptr),
    spectrum(nullptr), result{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, analysed_step(-1),
    warned_plane(false)
{
  std::string axis_name;    // resolved against the plane once all keywords are read
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "grid") == 0) {
      if (iarg + 3 > narg) error->all(FLERR, "Compute membrane/wrinkle grid needs Nx Ny");
      ngrid[0] = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      ngrid[1] = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (ngrid[0] < membrane::kMinWrinkleGrid || ngrid[1] < membrane::kMinWrinkleGrid)
        error->all(FLERR, "Compute membrane/wrinkle grid must be at least {} x {}, got {} x {}",
                   membrane::kMinWrinkleGrid, membrane::kMinWrinkleGrid, ngrid[0], ngrid[1]);
      iarg += 3;
    } else if (strcmp(arg[iarg], "axis") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR,
                   "Compute membrane/wrinkle axis needs x, y or both (an axis of the plane)");
      axis_name = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(arg[iarg], "plane") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Compute membrane/wrinkle plane needs xy, xz or yz");
      if (strcmp(arg[iarg + 1], "xy") == 0) {
        plane[0] = 0, plane[1] = 1, normal = 2;
      } else if (strcmp(arg[iarg + 1], "xz") == 0) {
        plane[0] = 0, plane[1] = 2, normal = 1;
      } else if (strcmp(arg[iarg + 1], "yz") == 0) {
        plane[0] = 1, plane[1] = 2, normal = 0;
      } else {
        error->all(FLERR, "Compute membrane/wrinkle plane must be xy, xz or yz, got {}",
                   arg[iarg + 1]);
      }
      iarg += 2;
    } else
      error->all(FLERR, "Unknown compute membrane/wrinkle keyword: {}", arg[iarg]);
  }
  if (domain->dimension != 3) error->all(FLERR, "Compute membrane/wrinkle requires 3d");
  const char first = kAxisNames[plane[0]], second = kAxisNames[plane[1]];
  if (axis_name.empty() || axis_name == std::string(1, first))
    axis = Axis::first;
  else if (axis_name == std::string(1, second))
    axis = Axis::second;
  else if (axis_name == "both")
    axis = Axis::both;
  else
    error->all(FLERR,
               "Compute membrane/wrinkle axis must be {}, {} or both (the axes of plane {}{}), "
               "got {}",
               first, second, first, second, axis_name);

  if (axis == Axis::first) {
    nfft[0] = ngrid[0];
    nfft[1] = 1;
  } else if (axis == Axis::second) {
    nfft[0] = ngrid[1];
    nfft[1] = 1;
  } else {
    nfft[0] = ngrid[0];
    nfft[1] = ngrid[1];
  }
  spectrum = new membrane::WrinkleSpectrum(nfft[0], nfft[1]);

  vector_flag = 1;
  size_vector = kVectorSize;
  extvector = 0;
  vector = result;
  array_flag = 1;
  size_array_rows = spectrum->nmodes();
  size_array_cols = kArrayColumns;
  extarray = 0;
  memory->create(array, size_array_rows, kArrayColumns, "membrane/wrinkle:array");
  for (int r = 0; r < size_array_rows; r++)
    for (int c = 0; c < kArrayColumns; c++) array[r][c] = 0.0;

  // unwrapped reference positions, kept in restart files
  id_fix = utils::strdup(std::string(id) + "_MEMBRANE_WRINKLE_STORE");
  fix = dynamic_cast<FixStoreAtom *>(
      modify->add_fix(fmt::format("{} {} STORE/ATOM 3 0 0 1", id_fix, group->names[igroup])));
  if (fix->restart_reset) {
    fix->restart_reset = 0;
  } else {
    double **xref = fix->astore;
    double **x = atom->x;
    imageint *image = atom->image;
    for (int i = 0; i < atom->nlocal; i++) domain->unmap(x[i], image[i], xref[i]);
  }
}

ComputeMembraneWrinkle::~ComputeMembraneWrinkle()
{
  if (modify->nfix) modify->delete_fix(id_fix);
  delete[] id_fix;
  delete spectrum;
  memory->destroy(array);
}

void ComputeMembraneWrinkle::init()
{
  fix = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(id_fix));
  if (!fix) error->all(FLERR, "Could not find compute membrane/wrinkle fix with ID {}", id_fix);
  reference_box();
  analysed_step = -1;    // atoms may have moved between runs at the same step
}

/* ----------------------------------------------------------------------
   reference bounding box of the group along the plane's two axes, and the
   periodic lengths; a WARNING (once) when the reference sheet is not in the
   plane (it spreads more along the normal than along an in-plane axis)
------------------------------------------------------------------------- */

void ComputeMembraneWrinkle::reference_box()
{
  double **xref = fix->astore;
  int *mask = atom->mask;
  double local[6], box[6];    // lo x, lo y, lo z, -hi x, -hi y, -hi z
  for (double &v : local) v = HUGE_VAL;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      local[k] = std::min(local[k], xref[i][k]);
      local[3 + k] = std::min(local[3 + k], -xref[i][k]);
    }
  }
  MPI_Allreduce(local, box, 6, MPI_DOUBLE, MPI_MIN, world);
  if (box[0] == HUGE_VAL)
    error->all(FLERR, "Compute membrane/wrinkle group {} has no atoms", group->names[igroup]);
  for (int k = 0; k < 2; k++) {
    ref_lo[k] = box[plane[k]];
    ref_hi[k] = -box[3 + plane[k]];
    const bool analysed = axis == Axis::both ||
        (k == 0 ? axis == Axis::first : axis == Axis::second);
    if (analysed && !(ref_hi[k] > ref_lo[k]))
      error->all(FLERR, "Compute membrane/wrinkle group {} has no reference extent along {}",
                 group->names[igroup], kAxisNames[plane[k]]);
    period[k] = ref_hi[k] > ref_lo[k]
        ? membrane::wrinkle_period_length(ref_lo[k], ref_hi[k], ngrid[k])
        : 0.0;
  }

  // the spreads along x, y, z; the sheet's plane is that of the two larger ones
  double spread[3];
  for (int k = 0; k < 3; k++) spread[k] = -box[3 + k] - box[k];
  const int thin = static_cast<int>(std::min_element(spread, spread + 3) - spread);
  const double narrow = std::min(spread[plane[0]], spread[plane[1]]);
  const double wide = std::max(spread[plane[0]], spread[plane[1]]);
  if (!warned_plane && spread[normal] > narrow && spread[normal] > kPlaneSpreadFraction * wide) {
    warned_plane = true;
    const int a = thin == 0 ? 1 : 0, b = thin == 2 ? 1 : 2;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Compute membrane/wrinkle {}: the reference sheet spreads {:.6g} along {} "
                     "(the normal of plane {}{}) but {:.6g} along {}: it is not in that plane, "
                     "the heights would be in-plane displacements; give the sheet's plane with "
                     "the keyword plane {}{}",
                     id, spread[normal], kAxisNames[normal], kAxisNames[plane[0]],
                     kAxisNames[plane[1]], spread[thin], kAxisNames[thin], kAxisNames[a],
                     kAxisNames[b]);
  }
}

/* ----------------------------------------------------------------------
   bin, reduce, transform; results valid for the current step
------------------------------------------------------------------------- */

void ComputeMembraneWrinkle::analyse()
{
  if (analysed_step == update->ntimestep) return;
  analysed_step = update->ntimestep;

  const int ncell = nfft[0] * nfft[1];
  std::vector<double> local(2 * ncell, 0.0), total(2 * ncell);    // sums of h, then counts
  double local_box[4] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL}, box[4];

  double delta[2];
  for (int k = 0; k < 2; k++)
    delta[k] = period[k] > 0.0 ? membrane::wrinkle_cell_size(ref_lo[k], ref_hi[k], ngrid[k]) : 0;

  double **xref = fix->astore;
  double **x = atom->x;
  imageint *image = atom->image;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    const double h = xu[normal] - xref[i][normal];    // h = (x - x_ref) . n
    const int cx = membrane::wrinkle_cell(xref[i][plane[0]], ref_lo[0], delta[0], ngrid[0]);
    const int cy = membrane::wrinkle_cell(xref[i][plane[1]], ref_lo[1], delta[1], ngrid[1]);
    const int c = axis == Axis::first ? cx : (axis == Axis::second ? cy : cx * ngrid[1] + cy);
    local[c] += h;
    local[ncell + c] += 1.0;
    for (int k = 0; k < 2; k++) {
      local_box[k] = std::min(local_box[k], xu[plane[k]]);
      local_box[2 + k] = std::min(local_box[2 + k], -xu[plane[k]]);
    }
  }
  MPI_Allreduce(local.data(), total.data(), 2 * ncell, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(local_box, box, 4, MPI_DOUBLE, MPI_MIN, world);

  const std::vector<double> sum(total.begin(), total.begin() + ncell);
  const std::vector<double> count(total.begin() + ncell, total.end());
  std::vector<double> h;
  if (!membrane::wrinkle_height_grid(sum, count, nfft[0], nfft[1], h))
    error->all(FLERR, "Compute membrane/wrinkle group {} has no atoms", group->names[igroup]);

  const double L0 = axis == Axis::second ? period[1] : period[0];
  const double L1 = axis == Axis::both ? period[1] : 1.0;
  const membrane::WrinkleResult res = spectrum->analyse(h, L0, L1);

  result[kLambda] = res.dominant.wavelength;
  result[kAmplitude] = res.dominant.amplitude;
  result[kRatio] = res.dominant.amplitude / res.dominant.wavelength;    // A / lambda
  for (int k = 0; k < 2; k++)
    result[kExtentX + k] = (box[k] == HUGE_VAL) ? 0.0 : -box[2 + k] - box[k];
  result[kPeriodX] = period[0];
  result[kPeriodY] = period[1];

  for (int r = 0; r < size_array_rows; r++) {
    const membrane::WrinkleMode &m = res.spectrum[r];
    array[r][0] = axis == Axis::second ? 0 : m.kx;
    array[r][1] = axis == Axis::second ? m.kx : m.ky;
    array[r][2] = m.wavelength;
    array[r][3] = m.power;
  }
}

void ComputeMembraneWrinkle::compute_vector()
{
  invoked_vector = update->ntimestep;
  analyse();
}

void ComputeMembraneWrinkle::compute_array()
{
  invoked_array = update->ntimestep;
  analyse();
}

double ComputeMembraneWrinkle::memory_usage()
{
  return static_cast<double>(size_array_rows) * kArrayColumns * sizeof(double);
}
