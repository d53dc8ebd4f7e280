/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: pair_style membrane/contact

   LAMMPS glue for membrane_contact_kernel.h: per neighbour pair it takes the
   two radii and the distance, asks membrane::sphere_contact() for the central
   force and the energy, scales both by the special_bonds lj factor and
   tallies them.  Contact only for delta = r_i + r_j - r > 0, so the neighbour
   list is a "size" list (like pair granular) and the per-type cutoff is the
   sum of the largest radii of the two types.
------------------------------------------------------------------------- */

#include "pair_membrane_contact.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "membrane_contact_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {

using membrane::ContactLaw;

constexpr int kHooke = static_cast<int>(ContactLaw::hooke);
constexpr int kHertz = static_cast<int>(ContactLaw::hertz);
constexpr double BIG = 1.0e300;
constexpr int kCoeffArgs = 4;    // pair_coeff I J law stiffness
// velocity Verlet is unstable for omega dt > 2; a Hooke contact of two spheres of mass m
// has omega = sqrt(Y / mu) with reduced mass mu >= m_min/2
constexpr double kVerletStabilityLimit = 2.0;

const char *law_name(int law)
{
  return law == kHertz ? "hertz" : "hooke";
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairMembraneContact::PairMembraneContact(LAMMPS *lmp) :
    Pair(lmp), law(nullptr), stiff(nullptr), maxrad(nullptr), check_overlap(1)
{
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  finitecutflag = 1;    // cutoff from the atoms' radii (neighbor collection/interval)
}

PairMembraneContact::~PairMembraneContact()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(law);
    memory->destroy(stiff);
    delete[] maxrad;
  }
}

/* ---------------------------------------------------------------------- */

void PairMembraneContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  eval(0, list->inum, atom->f, nullptr);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the contacts of the neighbor-list entries [ifrom, ito): forces into f,
   energy and virial through tally_contact() (thr: the thread's copies, for
   the /omp style; nullptr: this style's own sums)
------------------------------------------------------------------------- */

void PairMembraneContact::eval(int ifrom, int ito, double **f, ThrData *thr)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *special_lj = force->special_lj;
  const int newton_pair = force->newton_pair;

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  double evdwl = 0.0;
  for (int ii = ifrom; ii < ito; ii++) {
    const int i = ilist[ii];
    const double xtmp = x[i][0];
    const double ytmp = x[i][1];
    const double ztmp = x[i][2];
    const double radi = radius[i];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const int *lawi = law[itype];
    const double *stiffi = stiff[itype];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      if (factor_lj == 0.0) continue;

      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double delz = ztmp - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];

      double fpair, energy;
      if (!membrane::sphere_contact(static_cast<ContactLaw>(lawi[jtype]), stiffi[jtype], radi,
                                    radius[j], rsq, fpair, energy))
        continue;
      // an overlap beyond the smaller radius (centre distance below the larger radius) means
      // the integration has gone unstable: stop instead of producing garbage
      const double rbig = std::max(radi, radius[j]);
      if (check_overlap && rsq < rbig * rbig)
        error->one(
            FLERR,
            "Pair membrane/contact: atoms {} and {} overlap by {:.6g}, more than the smaller "
            "radius, at step {}: the run is unstable (time step too large for the contact "
            "stiffness, or atoms pushed together too fast)",
            atom->tag[i], atom->tag[j], radi + radius[j] - std::sqrt(rsq), update->ntimestep);
      fpair *= factor_lj;

      f[i][0] += delx * fpair;
      f[i][1] += dely * fpair;
      f[i][2] += delz * fpair;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }

      if (eflag_either) evdwl = factor_lj * energy;
      if (evflag) tally_contact(thr, i, j, nlocal, newton_pair, evdwl, fpair, delx, dely, delz);
    }
  }
}

void PairMembraneContact::tally_contact(ThrData * /*thr*/, int i, int j, int nlocal,
                                        int newton_pair, double evdwl, double fpair, double delx,
                                        double dely, double delz)
{
  ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
}

/* ---------------------------------------------------------------------- */

void PairMembraneContact::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;

  memory->create(setflag, np1, np1, "pair:setflag");
  for (int i = 1; i < np1; i++)
    for (int j = i; j < np1; j++) setflag[i][j] = 0;

  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(law, np1, np1, "pair:law");
  memory->create(stiff, np1, np1, "pair:stiffness");
  maxrad = new double[np1];
  for (int i = 0; i < np1; i++) maxrad[i] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_style membrane/contact [check/overlap yes|no]
------------------------------------------------------------------------- */

void PairMembraneContact::settings(int narg, char **arg)
{
  check_overlap = 1;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "check/overlap") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style membrane/contact check/overlap", error);
      check_overlap = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Pair style membrane/contact takes only the keyword check/overlap yes|no, got {}",
                 arg[iarg]);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J hooke Y   |   pair_coeff I J hertz Estar
------------------------------------------------------------------------- */

void PairMembraneContact::coeff(int narg, char **arg)
{
  if (narg != kCoeffArgs)
    error->all(FLERR,
               "Pair membrane/contact pair_coeff expects 4 arguments (I J hooke Y, or I J hertz "
               "Estar), got {}",
               narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  int law_one;
  if (strcmp(arg[2], "hooke") == 0)
    law_one = kHooke;
  else if (strcmp(arg[2], "hertz") == 0)
    law_one = kHertz;
  else
    error->all(FLERR, "Pair membrane/contact: unknown contact law '{}' (expected hooke or hertz)",
               arg[2]);

  const double stiff_one = utils::numeric(FLERR, arg[3], false, lmp);
  if (stiff_one < 0.0)
    error->all(FLERR, "Pair membrane/contact {} stiffness {} must be >= 0, got {}",
               law_name(law_one), law_one == kHertz ? "Estar" : "Y", stiff_one);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      law[i][j] = law_one;
      stiff[i][j] = stiff_one;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients" + utils::errorurl(21));
}

/* ---------------------------------------------------------------------- */

void PairMembraneContact::init_style()
{
  if (!atom->radius_flag)
    error->all(FLERR,
               "Pair style membrane/contact requires atoms with a radius (atom attribute radius, "
               "e.g. atom_style sphere or bpm/sphere)");

  neighbor->add_request(this, NeighConst::REQ_SIZE);

  // largest radius per type, including atoms that fix pour / fix deposit will insert

  const int ntypes = atom->ntypes;
  auto *onerad = new double[ntypes + 1];
  for (int t = 0; t <= ntypes; t++) onerad[t] = 0.0;
  for (const auto &pattern : {"^pour", "^deposit"}) {
    for (auto &ifix : modify->get_fix_by_style(pattern)) {
      for (int t = 1; t <= ntypes; t++) {
        int itype = t;
        const auto *rad = static_cast<double *>(ifix->extract("radius", itype));
        if (rad && *rad > 0.0) onerad[t] = std::max(onerad[t], *rad);
      }
    }
  }
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) onerad[type[i]] = std::max(onerad[type[i]], radius[i]);
  MPI_Allreduce(&onerad[1], &maxrad[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
  delete[] onerad;

  check_timestep();
}

/* ----------------------------------------------------------------------
   during a run in which a fix integrates, the time step must resolve the
   stiffest contact the run can reach: omega = sqrt(2 k / m_min) with k the
   contact stiffness dF/d(delta) of membrane_contact_kernel.h (hooke: Y;
   hertz: at the overlap the guard stops at, the smaller radius, of the
   largest spheres of the two types). run 0, minimize, write_data: no check
------------------------------------------------------------------------- */

void PairMembraneContact::check_timestep()
{
  if (update->whichflag != 1 || atom->natoms == 0) return;
  bool integrates = false;
  for (const auto &ifix : modify->get_fix_list())
    if (ifix->time_integrate) integrates = true;
  if (!integrates) return;
  double kmax = 0.0, mmin = 0.0;
  const double omega = stiffest_contact_omega(&kmax, &mmin);
  if (omega <= 0.0) return;
  const double omega_dt = omega * update->dt;
  if (omega_dt > kVerletStabilityLimit)
    error->all(FLERR,
               "Pair membrane/contact: time step {} is too large for contact stiffness {:.6g} and "
               "mass {:.6g}: omega*dt = {:.3g} > 2, velocity Verlet is unstable; use a time step "
               "below {:.3g}",
               update->dt, kmax, mmin, omega_dt, kVerletAccuracyLimit / omega);
  if (omega_dt > kVerletAccuracyLimit && comm->me == 0)
    error->warning(FLERR,
                   "Pair membrane/contact: time step {} resolves the stiffest contact poorly "
                   "(omega*dt = {:.3g}); a time step below {:.3g} is recommended",
                   update->dt, omega_dt, kVerletAccuracyLimit / omega);
}

double PairMembraneContact::stiffest_contact_omega(double *kmax_out, double *mmin_out)
{
  double kmax = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j] || maxrad[i] <= 0.0 || maxrad[j] <= 0.0) continue;
      const double rstar = membrane::effective_radius(maxrad[i], maxrad[j]);
      const double delta = std::min(maxrad[i], maxrad[j]);
      kmax = std::max(kmax,
                      membrane::contact_stiffness(static_cast<ContactLaw>(law[i][j]), stiff[i][j],
                                                  rstar, delta));
    }
  double mmin_local = BIG;
  for (int i = 0; i < atom->nlocal; i++)
    mmin_local = std::min(mmin_local, atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]);
  double mmin = BIG;
  MPI_Allreduce(&mmin_local, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
  if (kmax_out) *kmax_out = kmax;
  if (mmin_out) *mmin_out = mmin;
  if (kmax <= 0.0 || mmin >= BIG || mmin <= 0.0) return 0.0;
  return std::sqrt(2.0 * kmax / mmin);
}

/* ----------------------------------------------------------------------
   no mixing: every I,J must be set; cutoff = contact distance of the
   largest spheres of the two types
------------------------------------------------------------------------- */

double PairMembraneContact::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "Pair membrane/contact coefficients for type pair {} {} are not set (no mixing "
               "rule): use pair_coeff {} {} hooke Y or pair_coeff {} {} hertz Estar",
               i, j, i, j, i, j);

  law[j][i] = law[i][j];
  stiff[j][i] = stiff[i][j];

  if (maxrad[i] > 0.0 && maxrad[j] > 0.0) return maxrad[i] + maxrad[j];

  // no atom of type i or j (yet): the largest contact distance, so that the
  // neighbor bins stay sensible (as pair granular does)
  double cutmax = 0.0;
  for (int t = 1; t <= atom->ntypes; t++) cutmax = std::max(cutmax, 2.0 * maxrad[t]);
  return cutmax;
}

/* ---------------------------------------------------------------------- */

double PairMembraneContact::atom2cut(int i)
{
  return 2.0 * atom->radius[i];
}

double PairMembraneContact::radii2cut(double r1, double r2)
{
  return r1 + r2;
}

/* ----------------------------------------------------------------------
   restart: per I <= J the set flag, then law and stiffness
------------------------------------------------------------------------- */

void PairMembraneContact::write_restart(FILE *fp)
{
  fwrite(&check_overlap, sizeof(int), 1, fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&law[i][j], sizeof(int), 1, fp);
        fwrite(&stiff[i][j], sizeof(double), 1, fp);
      }
    }
  }
}

void PairMembraneContact::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  if (me == 0) utils::sfread(FLERR, &check_overlap, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&check_overlap, 1, MPI_INT, 0, world);
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) {
          utils::sfread(FLERR, &law[i][j], sizeof(int), 1, fp, nullptr, error);
          utils::sfread(FLERR, &stiff[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&law[i][j], 1, MPI_INT, 0, world);
        MPI_Bcast(&stiff[i][j], 1, MPI_DOUBLE, 0, world);
        if (law[i][j] != kHooke && law[i][j] != kHertz)
          error->all(FLERR,
                     "Pair membrane/contact: invalid contact law {} for types {} {} in "
                     "restart file",
                     law[i][j], i, j);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   data file: "Pair Coeffs" (I I) and "PairIJ Coeffs" (all I <= J)
------------------------------------------------------------------------- */

void PairMembraneContact::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    utils::print(fp, "{} {} {:.17g}\n", i, law_name(law[i][i]), stiff[i][i]);
}

void PairMembraneContact::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      utils::print(fp, "{} {} {} {:.17g}\n", i, j, law_name(law[i][j]), stiff[i][j]);
}

/* ---------------------------------------------------------------------- */

double PairMembraneContact::single(int i, int j, int itype, int jtype, double rsq,
                                   double /*factor_coul*/, double factor_lj, double &fforce)
{
  double fpair, energy;
  membrane::sphere_contact(static_cast<ContactLaw>(law[itype][jtype]), stiff[itype][jtype],
                           atom->radius[i], atom->radius[j], rsq, fpair, energy);
  fforce = factor_lj * fpair;
  return factor_lj * energy;
}

/* ----------------------------------------------------------------------
   "stiffness": per type pair Y (hooke) or E* (hertz), e.g. for fix adapt
------------------------------------------------------------------------- */

void *PairMembraneContact::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "stiffness") == 0) return (void *) stiff;
  return nullptr;
}
