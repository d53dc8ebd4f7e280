/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix membrane/nve

   LAMMPS glue for membrane_integrator_kernel.h and membrane_damping_kernel.h:
   per atom of the group, at initial_integrate the half kick, the drift and
   the orientation update (I1)-(I3); at final_integrate the damping force and
   torque (D1) added to f and t with the dissipated energy (D2), then the half
   kick (I1). With rotate richardson and the damping of fix membrane/damping
   defined last among the post_force fixes, every number equals fix
   nve/bpm/sphere + fix membrane/damping bit for bit (one pass fewer).
------------------------------------------------------------------------- */

#include "fix_membrane_nve.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "respa.h"
#include "update.h"

#include "membrane_damping_kernel.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr double kDiscInertia = 0.5;    // I = m r^2 / 2 (fix nve/bpm/sphere disc)
}    // namespace

/* ---------------------------------------------------------------------- */

FixMembraneNVE::FixMembraneNVE(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), gamma_t(0.0), gamma_r(0.0), inertia(membrane::kSolidSphereInertia),
    rule(membrane::OrientationUpdate::cayley), dtv(0.0), dtf(0.0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "damp") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix membrane/nve damp", error);
      gamma_t = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      gamma_r = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (gamma_t < 0.0 || gamma_r < 0.0)
        error->all(FLERR, "Fix membrane/nve damp gamma_t gamma_r must be >= 0, got {} {}", gamma_t,
                   gamma_r);
      iarg += 3;
    } else if (strcmp(arg[iarg], "rotate") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix membrane/nve rotate", error);
      if (strcmp(arg[iarg + 1], "richardson") == 0)
        rule = membrane::OrientationUpdate::richardson;
      else if (strcmp(arg[iarg + 1], "cayley") == 0)
        rule = membrane::OrientationUpdate::cayley;
      else if (strcmp(arg[iarg + 1], "exact") == 0)
        rule = membrane::OrientationUpdate::exact;
      else
        error->all(FLERR, "Fix membrane/nve rotate must be richardson, cayley or exact, got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "disc") == 0) {
      if (domain->dimension != 2)
        error->all(FLERR, "Fix membrane/nve disc requires a 2d simulation (dimension 2)");
      inertia = kDiscInertia;
      iarg++;
    } else {
      error->all(FLERR,
                 "Unknown fix membrane/nve keyword '{}': the keywords are damp, rotate and disc",
                 arg[iarg]);
    }
  }
  if (!atom->quat_flag || !atom->radius_flag || !atom->omega_flag || !atom->torque_flag ||
      !atom->rmass_flag)
    error->all(FLERR,
               "Fix membrane/nve requires atoms with quat, omega, torque, radius and per-atom "
               "mass: use atom_style bpm/sphere");

  time_integrate = 1;
  dynamic_group_allow = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = membrane_tally::kParts;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  restart_global = 1;
}

int FixMembraneNVE::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixMembraneNVE::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR,
               "Fix membrane/nve does not support run_style respa; the multiple time stepping "
               "of a membrane is bond_style membrane/beam every k");
  reset_dt();
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && radius[i] <= 0.0)
      error->one(FLERR,
                 "Fix membrane/nve requires extended particles: atom {} has radius {}; give "
                 "every atom of the group a positive diameter",
                 atom->tag[i], radius[i]);
}

void FixMembraneNVE::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// the atoms integrated: the first group's when the fix is on it (as fix nve)
int FixMembraneNVE::integrated_atoms() const
{
  return igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
}

/* ----------------------------------------------------------------------
   setup: the damping enters the first force evaluation (as fix
   membrane/damping's setup); no step has been taken, nothing is dissipated
------------------------------------------------------------------------- */

void FixMembraneNVE::setup(int /*vflag*/)
{
  reset_dt();
  damp_range(0, integrated_atoms());
}

void FixMembraneNVE::initial_integrate(int /*vflag*/)
{
  initial_atoms();
}

void FixMembraneNVE::final_integrate()
{
  Dissipated step;
  final_atoms(true, step);
  tally_.add(step);
}

void FixMembraneNVE::initial_atoms()
{
  initial_range(0, integrated_atoms());
}

void FixMembraneNVE::final_atoms(bool tally, Dissipated &step)
{
  final_range(0, integrated_atoms(), tally, step);
}

/* ----------------------------------------------------------------------
   (I1)-(I3) for the local atoms [from, to): the stock fix's order of
   operations (I = c (r^2 m), dtf / m, dtf / I)
------------------------------------------------------------------------- */

void FixMembraneNVE::initial_range(int from, int to)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double **quat = atom->quat;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    membrane::half_kick(v[i], f[i], dtf / rmass[i]);    // (I1)
    membrane::drift(x[i], v[i], dtv);                   // (I2)
    const double I = inertia * (radius[i] * radius[i] * rmass[i]);
    membrane::half_kick(omega[i], torque[i], dtf / I);    // (I1)
    membrane::rotate(rule, quat[i], omega[i], dtv);       // (I3)
  }
}

/* ----------------------------------------------------------------------
   (I4) and (I1) for the local atoms [from, to): the damping of fix
   membrane/damping (its kernel call, its tally), then the half kick
------------------------------------------------------------------------- */

void FixMembraneNVE::final_range(int from, int to, bool tally, Dissipated &step)
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const bool translation = gamma_t > 0.0, rotation = gamma_r > 0.0;
  const double dt = update->dt;
  double dissipated_t = 0.0, dissipated_r = 0.0;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass[i];
    if (translation) dissipated_t += membrane::apply_damping(gamma_t, m, dt, v[i], f[i]);
    if (rotation) {
      const double I_tally = membrane::sphere_inertia(m, radius[i], inertia);
      dissipated_r += membrane::apply_damping(gamma_r, I_tally, dt, omega[i], torque[i]);
    }
    membrane::half_kick(v[i], f[i], dtf / m);
    const double I = inertia * (radius[i] * radius[i] * m);
    membrane::half_kick(omega[i], torque[i], dtf / I);
  }
  if (!tally) return;
  step.energy[membrane_tally::kTranslation] += dissipated_t;
  step.energy[membrane_tally::kRotation] += dissipated_r;
}

// (D1) alone, for setup
void FixMembraneNVE::damp_range(int from, int to)
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const int *mask = atom->mask;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    double fd[3];
    membrane::damping_force(gamma_t, v[i], fd);
    for (int k = 0; k < 3; k++) f[i][k] += fd[k];
    membrane::damping_force(gamma_r, omega[i], fd);
    for (int k = 0; k < 3; k++) torque[i][k] += fd[k];
  }
}

/* ----------------------------------------------------------------------
   E_d and its parts; the tally continues across write_restart / read_restart
------------------------------------------------------------------------- */

double FixMembraneNVE::compute_scalar()
{
  return tally_.value(world, update->ntimestep);
}

double FixMembraneNVE::compute_vector(int n)
{
  return tally_.value(world, update->ntimestep, n);
}

void FixMembraneNVE::write_restart(FILE *fp)
{
  tally_.write(fp, world, comm->me, update->ntimestep);
}

void FixMembraneNVE::restart(char *buf)
{
  tally_.read(buf);
}
