/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: fix nve/bpm/sphere/omp (see the header). The loop
   bodies are those of LAMMPS's src/BPM/fix_nve_bpm_sphere.cpp (4 Feb 2025),
   one atom per iteration; tests/styles/test_omp_variants.cpp compares the two
   bit for bit.
------------------------------------------------------------------------- */

#include "fix_nve_bpm_sphere_omp.h"

#include "atom.h"
#include "comm.h"
#include "math_extra.h"

#include "membrane_kernel_defs.h"
#include "membrane_omp.h"

using namespace LAMMPS_NS;

namespace {

// Quaternions updated kLanes atoms at a time: the loop over the lanes vectorises.
constexpr int kLanes = 8;

// MathExtra::richardson_sphere (src/math_extra.cpp) on each lane of q (4 x kLanes) with
// the spins w (3 x kLanes): the same operations in the same order, through the same inline
// helpers (vecquat, qnormalize), so each lane's result is the stock function's bit for bit
// (this file is compiled with -ffp-contract=off: no fused multiply-adds in the vector clones).
MEMBRANE_TARGET_CLONES void richardson_lanes(double q[4][kLanes], double w[3][kLanes], double dtq)
{
  for (int l = 0; l < kLanes; l++) {
    double ql[4] = {q[0][l], q[1][l], q[2][l], q[3][l]};
    double wl[3] = {w[0][l], w[1][l], w[2][l]};
    double wq[4];
    MathExtra::vecquat(wl, ql, wq);
    double qfull[4];
    for (int k = 0; k < 4; k++) qfull[k] = ql[k] + dtq * wq[k];
    MathExtra::qnormalize(qfull);
    double qhalf[4];
    for (int k = 0; k < 4; k++) qhalf[k] = ql[k] + 0.5 * dtq * wq[k];
    MathExtra::qnormalize(qhalf);
    MathExtra::vecquat(wl, qhalf, wq);
    for (int k = 0; k < 4; k++) qhalf[k] += 0.5 * dtq * wq[k];
    MathExtra::qnormalize(qhalf);
    for (int k = 0; k < 4; k++) ql[k] = 2.0 * qhalf[k] - qfull[k];
    MathExtra::qnormalize(ql);
    for (int k = 0; k < 4; k++) q[k][l] = ql[k];
  }
}

}    // namespace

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
  membrane::thread_for(integrated_atoms(), comm->nthreads, [this](int from, int to, int) {
    initial_range(from, to);
  });
}

/* ----------------------------------------------------------------------
   the stock fix's half-kick and drift of v, x and omega, atom by atom, and
   its quaternion update, kLanes atoms at a time
------------------------------------------------------------------------- */

void FixNVEBPMSphereOMP::initial_range(int from, int to)
{
  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  double **quat = atom->quat;
  const int *mask = atom->mask;
  const double dtq = 0.5 * dtv;

  int lane_atom[kLanes];
  double q[4][kLanes], w[3][kLanes];
  int count = 0;
  auto flush = [&]() {
    for (int l = count; l < kLanes; l++) {    // pad with lane 0 (results not used)
      for (auto &column : q) column[l] = column[0];
      for (auto &column : w) column[l] = column[0];
    }
    richardson_lanes(q, w, dtq);
    for (int l = 0; l < count; l++)
      for (int k = 0; k < 4; k++) quat[lane_atom[l]][k] = q[k][l];
    count = 0;
  };
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    half_kick(i);
    for (int k = 0; k < 3; k++) x[i][k] += dtv * v[i][k];
    for (int k = 0; k < 4; k++) q[k][count] = quat[i][k];
    for (int k = 0; k < 3; k++) w[k][count] = omega[i][k];
    lane_atom[count++] = i;
    if (count == kLanes) flush();
  }
  if (count > 0) flush();
}

void FixNVEBPMSphereOMP::final_integrate()
{
  const int *mask = atom->mask;
  membrane::thread_for(integrated_atoms(), comm->nthreads, [&](int from, int to, int) {
    for (int i = from; i < to; i++)
      if (mask[i] & groupbit) half_kick(i);
  });
}

// the stock fix's half step of v (force) and omega (torque, I = inertia m r^2) of atom i
void FixNVEBPMSphereOMP::half_kick(int i) const
{
  double *v = atom->v[i], *omega = atom->omega[i];
  const double *f = atom->f[i], *torque = atom->torque[i];
  const double m = atom->rmass[i], r = atom->radius[i];
  const double dtfm = dtf / m;
  for (int k = 0; k < 3; k++) v[k] += dtfm * f[k];
  const double particle_inertia = inertia * (r * r * m);
  const double dtirotate = dtf / particle_inertia;
  for (int k = 0; k < 3; k++) omega[k] += dtirotate * torque[k];
}
