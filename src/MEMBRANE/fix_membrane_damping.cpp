/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/damping

   LAMMPS glue for membrane_damping_kernel.h: per atom of the group it adds
   f_d = -gamma_t v and t_d = -gamma_r omega at post_force and accumulates
   the dissipated energy of the velocity-Verlet step (kernel, Eq. (*)).
------------------------------------------------------------------------- */

#include "fix_membrane_damping.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "membrane_checks.h"
#include "update.h"

#include "membrane_damping_kernel.h"

using namespace LAMMPS_NS;
using namespace FixConst;

using membrane_tally::kRotation;
using membrane_tally::kTranslation;

/* ---------------------------------------------------------------------- */

FixMembraneDamping::FixMembraneDamping(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), gamma_t(0.0), gamma_r(0.0),
    inertia_prefactor(membrane::kSolidSphereInertia)
{
  if (narg != 5)
    error->all(FLERR, "Fix membrane/damping expects 2 arguments (gamma_t gamma_r), got {}",
               narg - 3);
  gamma_t = utils::numeric(FLERR, arg[3], false, lmp);
  gamma_r = utils::numeric(FLERR, arg[4], false, lmp);
  if (gamma_t < 0.0)
    error->all(FLERR, "Fix membrane/damping gamma_t must be >= 0, got {}", gamma_t);
  if (gamma_r < 0.0)
    error->all(FLERR, "Fix membrane/damping gamma_r must be >= 0, got {}", gamma_r);
  if (gamma_r > 0.0 && (!atom->omega_flag || !atom->torque_flag || !atom->radius_flag))
    error->all(FLERR,
               "Fix membrane/damping gamma_r > 0 requires atoms with omega, torque and radius "
               "(e.g. atom_style bpm/sphere or sphere)");

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  restart_global = 1;
  dynamic_group_allow = 1;
}

int FixMembraneDamping::setmask()
{
  return POST_FORCE;
}

void FixMembraneDamping::init()
{
  if (!atom->rmass_flag && !atom->mass_setflag)
    error->all(FLERR, "Fix membrane/damping requires per-atom or per-type masses");
  // the rotational tally needs the integrator's moment of inertia (fix nve/bpm/sphere disc)
  inertia_prefactor = membrane_checks::inertia_prefactor(lmp, groupbit);
}

/* ----------------------------------------------------------------------
   setup: the damping force enters the first force evaluation; no step has
   been taken, so nothing is dissipated yet
------------------------------------------------------------------------- */

void FixMembraneDamping::setup(int /*vflag*/)
{
  apply(false);
}

void FixMembraneDamping::post_force(int /*vflag*/)
{
  apply(true);
}

void FixMembraneDamping::apply(bool tally)
{
  Dissipated step;
  damp_atoms(tally, step);
  tally_.add(step);
}

void FixMembraneDamping::damp_atoms(bool tally, Dissipated &step)
{
  damp_range(0, atom->nlocal, tally, step);
}

/* ----------------------------------------------------------------------
   the damping of local atoms [from, to) (D1) and, with tally, this step's
   dissipated energies (D2) added to `step`
------------------------------------------------------------------------- */

void FixMembraneDamping::damp_range(int from, int to, bool tally, Dissipated &step)
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const bool rotation = gamma_r > 0.0;
  const double dt = update->dt;
  // summed in registers (not through memory per atom)
  double dissipated_t = 0.0, dissipated_r = 0.0;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    const double dE_t = membrane::apply_damping(gamma_t, m, dt, v[i], f[i]);    // (D1), (D2)
    if (tally) dissipated_t += dE_t;
    if (!rotation) continue;
    const double I = membrane::sphere_inertia(m, radius[i], inertia_prefactor);
    const double dE_r = membrane::apply_damping(gamma_r, I, dt, omega[i], torque[i]);
    if (tally) dissipated_r += dE_r;
  }
  step.energy[kTranslation] += dissipated_t;
  step.energy[kRotation] += dissipated_r;
}

/* ----------------------------------------------------------------------
   E_d and its parts; the tally continues across write_restart / read_restart
------------------------------------------------------------------------- */

double FixMembraneDamping::compute_scalar()
{
  return tally_.value(world, update->ntimestep);
}

double FixMembraneDamping::compute_vector(int n)
{
  return tally_.value(world, update->ntimestep, n);
}

void FixMembraneDamping::write_restart(FILE *fp)
{
  tally_.write(fp, world, comm->me, update->ntimestep);
}

void FixMembraneDamping::restart(char *buf)
{
  tally_.read(buf);
}
