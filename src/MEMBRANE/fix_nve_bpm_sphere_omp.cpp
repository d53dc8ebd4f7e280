/* ----------------------------------------------------------------------
   MEMBRANE package: fix nve/bpm/sphere/omp (see the header). The loop
   bodies are those of LAMMPS's src/BPM/fix_nve_bpm_sphere.cpp (4 Feb 2025),
   one atom per iteration; tests/styles/test_omp_variants.cpp compares the two
   bit for bit.
------------------------------------------------------------------------- */

#include "fix_nve_bpm_sphere_omp.h"

#include "atom.h"
#include "math_extra.h"

using namespace LAMMPS_NS;

FixNVEBPMSphereOMP::FixNVEBPMSphereOMP(LAMMPS *lmp, int narg, char **arg) :
    FixNVEBPMSphere(lmp, narg, arg)
{
}

// the atoms the stock fix integrates: the first group's when the fix is on it
int FixNVEBPMSphereOMP::integrated_atoms() const
{
  return igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
}

void FixNVEBPMSphereOMP::initial_integrate(int /*vflag*/)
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
  const int nlocal = integrated_atoms();
  const double dtq = 0.5 * dtv;

#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int k = 0; k < 3; k++) {
      v[i][k] += dtfm * f[i][k];
      x[i][k] += dtv * v[i][k];
    }
    const double particle_inertia = inertia * (radius[i] * radius[i] * rmass[i]);
    const double dtirotate = dtf / particle_inertia;
    for (int k = 0; k < 3; k++) omega[i][k] += dtirotate * torque[i][k];
    MathExtra::richardson_sphere(quat[i], omega[i], dtq);
  }
}

void FixNVEBPMSphereOMP::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = integrated_atoms();

#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
    const double particle_inertia = inertia * (radius[i] * radius[i] * rmass[i]);
    const double dtirotate = dtf / particle_inertia;
    for (int k = 0; k < 3; k++) omega[i][k] += dtirotate * torque[i][k];
  }
}
