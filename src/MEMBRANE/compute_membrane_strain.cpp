/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: compute membrane/strain

   LAMMPS glue for membrane_strain_kernel.h: every membrane/beam bond with
   both atoms in the group is counted once (newton_bond on: by the atom that
   stores it; off: by the end with the smaller ID), with its rest length from
   the beam's reference state; the statistics are merged over processors.
------------------------------------------------------------------------- */

#include "compute_membrane_strain.h"

#include "atom.h"
#include "bond_membrane_beam.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "membrane_checks.h"
#include "update.h"

#include "membrane_strain_kernel.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID group membrane/strain [threshold eps]
------------------------------------------------------------------------- */

ComputeMembraneStrain::ComputeMembraneStrain(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), threshold(membrane::kDefaultStrainThreshold),
    beam(nullptr), values{0.0, 0.0, 0.0, 0.0}
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "threshold") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "compute membrane/strain threshold", error);
      threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown compute membrane/strain keyword: {}", arg[iarg]);
  }
  if (atom->molecular == Atom::ATOMIC)
    error->all(FLERR,
               "Compute membrane/strain requires bonded atoms (a molecular atom style, e.g. "
               "bpm/sphere)");
  vector_flag = 1;
  size_vector = kNumValues;
  extvector = 0;
  vector = values;
}

/* ---------------------------------------------------------------------- */

void ComputeMembraneStrain::init()
{
  beam = membrane_checks::find_beam(lmp);    // also membrane/beam/omp, and in bond_style hybrid
  if (!beam)
    error->all(FLERR,
               "Compute membrane/strain requires bond_style membrane/beam (alone or in "
               "bond_style hybrid)");
}

/* ---------------------------------------------------------------------- */

void ComputeMembraneStrain::compute_vector()
{
  invoked_vector = update->ntimestep;
  double **x = atom->x;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  const int newton_bond = force->newton_bond;
  const int nlocal = atom->nlocal;

  membrane::StrainSummary local;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0)
        error->one(FLERR,
                   "Compute membrane/strain: bond partner {} of atom {} is missing (raise "
                   "comm_modify cutoff)",
                   atom->bond_atom[i][m], tag[i]);
      if (!(mask[j] & groupbit)) continue;
      if (!newton_bond && tag[i] > tag[j]) continue;
      const double L0 = beam->rest_length(i, m);
      if (!(L0 > 0.0)) continue;    // reference not taken yet (no run so far)
      j = domain->closest_image(i, j);
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      local.add(std::sqrt(dx * dx + dy * dy + dz * dz), L0, radius[i] + radius[j], threshold);
    }
  }

  // merge: max over processors of max (of non-empty ones), sums of the rest
  const double mine_max = local.count > 0.0 ? local.max_strain : -HUGE_VAL;
  double gmax = 0.0;
  MPI_Allreduce(&mine_max, &gmax, 1, MPI_DOUBLE, MPI_MAX, world);
  const double sums[4] = {local.sum_strain, local.count, local.above, local.longer};
  double gsum[4];
  MPI_Allreduce(sums, gsum, 4, MPI_DOUBLE, MPI_SUM, world);
  membrane::StrainSummary all;
  all.sum_strain = gsum[0];
  all.count = gsum[1];
  all.above = gsum[2];
  all.longer = gsum[3];
  all.max_strain = all.count > 0.0 ? gmax : 0.0;

  values[0] = all.max_strain;
  values[1] = all.mean();
  values[2] = all.fraction_above();
  values[3] = all.longer;
}
