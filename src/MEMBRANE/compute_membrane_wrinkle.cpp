/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: compute membrane/wrinkle

   LAMMPS glue for membrane_wrinkle_kernel.h. The reference is the unwrapped
   positions when the compute is defined (internal fix STORE/ATOM, kept in
   restart files); the reference plane is xy with normal z. Heights
   h_i = (x_i - x_ref,i) . z are binned by reference (x, y) onto the grid,
   summed over the ranks, and every rank transforms the same grid.
------------------------------------------------------------------------- */

#include "compute_membrane_wrinkle.h"

#include "atom.h"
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
constexpr int kNormal = 2;          // reference normal: z
constexpr int kArrayColumns = 4;    // kx, ky, wavelength, power
constexpr int kVectorSize = 7;
enum Output { kLambda, kAmplitude, kRatio, kExtentX, kExtentY, kPeriodX, kPeriodY };
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeMembraneWrinkle::ComputeMembraneWrinkle(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), axis(Axis::x), ngrid{kDefaultGrid, kDefaultGrid}, nfft{1, 1},
    ref_lo{0.0, 0.0}, ref_hi{0.0, 0.0}, period{0.0, 0.0}, id_fix(nullptr), fix(nullptr),
    spectrum(nullptr), result{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, analysed_step(-1)
{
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
      if (iarg + 2 > narg) error->all(FLERR, "Compute membrane/wrinkle axis needs x, y or both");
      if (strcmp(arg[iarg + 1], "x") == 0)
        axis = Axis::x;
      else if (strcmp(arg[iarg + 1], "y") == 0)
        axis = Axis::y;
      else if (strcmp(arg[iarg + 1], "both") == 0)
        axis = Axis::both;
      else
        error->all(FLERR, "Compute membrane/wrinkle axis must be x, y or both, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown compute membrane/wrinkle keyword: {}", arg[iarg]);
  }
  if (domain->dimension != 3) error->all(FLERR, "Compute membrane/wrinkle requires 3d");

  if (axis == Axis::x) {
    nfft[0] = ngrid[0];
    nfft[1] = 1;
  } else if (axis == Axis::y) {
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
   reference bounding box of the group in x and y, and the periodic lengths
------------------------------------------------------------------------- */

void ComputeMembraneWrinkle::reference_box()
{
  double **xref = fix->astore;
  int *mask = atom->mask;
  double local[4] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL}, box[4];    // lo x, lo y, -hi x, -hi y
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 2; k++) {
      local[k] = std::min(local[k], xref[i][k]);
      local[2 + k] = std::min(local[2 + k], -xref[i][k]);
    }
  }
  MPI_Allreduce(local, box, 4, MPI_DOUBLE, MPI_MIN, world);
  if (box[0] == HUGE_VAL)
    error->all(FLERR, "Compute membrane/wrinkle group {} has no atoms", group->names[igroup]);
  const char *names = "xy";
  for (int k = 0; k < 2; k++) {
    ref_lo[k] = box[k];
    ref_hi[k] = -box[2 + k];
    const bool analysed = axis == Axis::both || (k == 0 ? axis == Axis::x : axis == Axis::y);
    if (analysed && !(ref_hi[k] > ref_lo[k]))
      error->all(FLERR, "Compute membrane/wrinkle group {} has no reference extent along {}",
                 group->names[igroup], names[k]);
    period[k] = ref_hi[k] > ref_lo[k]
        ? membrane::wrinkle_period_length(ref_lo[k], ref_hi[k], ngrid[k])
        : 0.0;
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
    const double h = xu[kNormal] - xref[i][kNormal];    // h = (x - x_ref) . n, n = z
    const int cx = membrane::wrinkle_cell(xref[i][0], ref_lo[0], delta[0], ngrid[0]);
    const int cy = membrane::wrinkle_cell(xref[i][1], ref_lo[1], delta[1], ngrid[1]);
    const int c = axis == Axis::x ? cx : (axis == Axis::y ? cy : cx * ngrid[1] + cy);
    local[c] += h;
    local[ncell + c] += 1.0;
    for (int k = 0; k < 2; k++) {
      local_box[k] = std::min(local_box[k], xu[k]);
      local_box[2 + k] = std::min(local_box[2 + k], -xu[k]);
    }
  }
  MPI_Allreduce(local.data(), total.data(), 2 * ncell, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(local_box, box, 4, MPI_DOUBLE, MPI_MIN, world);

  const std::vector<double> sum(total.begin(), total.begin() + ncell);
  const std::vector<double> count(total.begin() + ncell, total.end());
  std::vector<double> h;
  if (!membrane::wrinkle_height_grid(sum, count, nfft[0], nfft[1], h))
    error->all(FLERR, "Compute membrane/wrinkle group {} has no atoms", group->names[igroup]);

  const double L0 = axis == Axis::y ? period[1] : period[0];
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
    array[r][0] = axis == Axis::y ? 0 : m.kx;
    array[r][1] = axis == Axis::y ? m.kx : m.ky;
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
