/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: velocity Verlet for rotating spheres (header-only).

   Used by fix membrane/nve (the fused integrator) and fix membrane/fire (its
   half step back). No LAMMPS includes.

   Reference: doc/design.rst, "Time integration" (I1)-(I4).

   (I1) half kick   v     += dt/2 f / m        omega += dt/2 t / I,  I = c m r^2
   (I2) drift       x     += dt v
   (I3) orientation q     <- R(omega, dt) q    (dq/dt = 1/2 omega q, omega in the space frame)
   (I4) damping     f     += -gamma_t v,  t += -gamma_r omega  at the second half kick, with
                    the dissipated energy of membrane_damping_kernel.h (D1), (D2)

   A sphere's kinetic energy does not depend on its orientation, so between two half kicks
   omega is constant and the exact orientation update of (I3) is the rotation by the angle
   |omega| dt about omega:  R = (cos(theta/2), sin(theta/2) omega/|omega|),
   theta = |omega| dt.  Three updates are offered:
   - richardson: MathExtra::richardson_sphere of LAMMPS (fix nve/bpm/sphere): two normalized
     Euler half steps and one full step combined; the same operations in the same order, so
     the stock fix's results bit for bit (compile without FP contraction);
   - cayley: R = (1 + a)^2 / (1 + |a|^2) with the pure quaternion a = omega dt / 4, the Cayley
     transform of the half step applied twice: a unit quaternion by construction (no
     square root, no trigonometry; one Newton step on |q| against round-off), the rotation by 4 atan(theta/4) =
     theta - theta^3/48 + O(theta^5);
   - exact: R as above (a square root, a sine, a cosine).
   Each normalized Euler step of richardson is the rotation by 2 atan(theta_step/2); its
   extrapolation leaves an angle error of order theta^3/24 per step
   (tests/unit/test_integrator_kernel.cpp measures the three against the closed form).
------------------------------------------------------------------------- */

#ifndef MEMBRANE_INTEGRATOR_KERNEL_H
#define MEMBRANE_INTEGRATOR_KERNEL_H

#include "membrane_kernel_defs.h"

#include <cmath>

namespace membrane {

enum class OrientationUpdate { richardson, cayley, exact };

// c = a b with the pure quaternion a = (0, a[0..2]): MathExtra::vecquat (math_extra.h)
inline void vec_quat(const double a[3], const double b[4], double c[4])
{
  c[0] = -a[0] * b[1] - a[1] * b[2] - a[2] * b[3];
  c[1] = b[0] * a[0] + a[1] * b[3] - a[2] * b[2];
  c[2] = b[0] * a[1] + a[2] * b[1] - a[0] * b[3];
  c[3] = b[0] * a[2] + a[0] * b[2] - a[1] * b[1];
}

// q / |q|: MathExtra::qnormalize (math_extra.h)
inline void quat_normalize(double q[4])
{
  const double norm = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  q[0] *= norm;
  q[1] *= norm;
  q[2] *= norm;
  q[3] *= norm;
}

// c = a b (Hamilton product of two quaternions; c must not alias a or b)
inline void quat_product(const double a[4], const double b[4], double c[4])
{
  c[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  c[1] = a[0] * b[1] + b[0] * a[1] + a[2] * b[3] - a[3] * b[2];
  c[2] = a[0] * b[2] + b[0] * a[2] + a[3] * b[1] - a[1] * b[3];
  c[3] = a[0] * b[3] + b[0] * a[3] + a[1] * b[2] - a[2] * b[1];
}

// (I3), richardson: MathExtra::richardson_sphere(q, w, dtq) with dtq = dt/2, operation for
// operation (math_extra.cpp)
inline void rotate_richardson(double q[4], const double w[3], double dt)
{
  const double dtq = 0.5 * dt;
  double wq[4];
  vec_quat(w, q, wq);
  double qfull[4];
  for (int k = 0; k < 4; k++) qfull[k] = q[k] + dtq * wq[k];
  quat_normalize(qfull);
  double qhalf[4];
  for (int k = 0; k < 4; k++) qhalf[k] = q[k] + 0.5 * dtq * wq[k];
  quat_normalize(qhalf);
  vec_quat(w, qhalf, wq);
  for (int k = 0; k < 4; k++) qhalf[k] += 0.5 * dtq * wq[k];
  quat_normalize(qhalf);
  for (int k = 0; k < 4; k++) q[k] = 2.0 * qhalf[k] - qfull[k];
  quat_normalize(q);
}

// q <- q (3 - |q|^2) / 2: one Newton step towards |q| = 1 (no square root), which keeps the
// round-off of many products of unit quaternions from adding up (|q| - 1 -> O((|q| - 1)^2))
inline void quat_renormalize(double q[4])
{
  const double s = 0.5 * (3.0 - (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]));
  for (int k = 0; k < 4; k++) q[k] *= s;
}

// (I3), cayley: q <- R q, R = (1 + a)^2 / (1 + |a|^2), a = (0, w dt/4)
inline void rotate_cayley(double q[4], const double w[3], double dt)
{
  const double a[3] = {0.25 * dt * w[0], 0.25 * dt * w[1], 0.25 * dt * w[2]};
  const double aa = dot3(a, a);
  const double s = 1.0 / (1.0 + aa);
  const double R[4] = {(1.0 - aa) * s, 2.0 * s * a[0], 2.0 * s * a[1], 2.0 * s * a[2]};
  const double q0[4] = {q[0], q[1], q[2], q[3]};
  quat_product(R, q0, q);
  quat_renormalize(q);
}

// (I3), exact: q <- R q, R = (cos(theta/2), sin(theta/2) w/|w|), theta = |w| dt
inline void rotate_exact(double q[4], const double w[3], double dt)
{
  const double wn = std::sqrt(dot3(w, w));
  if (wn == 0.0) return;
  const double half = 0.5 * wn * dt;
  const double s = std::sin(half) / wn;
  const double R[4] = {std::cos(half), s * w[0], s * w[1], s * w[2]};
  const double q0[4] = {q[0], q[1], q[2], q[3]};
  quat_product(R, q0, q);
  quat_renormalize(q);
}

// (I3) with the chosen update
MEMBRANE_INLINE void rotate(OrientationUpdate rule, double q[4], const double w[3], double dt)
{
  switch (rule) {
    case OrientationUpdate::richardson:
      rotate_richardson(q, w, dt);
      break;
    case OrientationUpdate::cayley:
      rotate_cayley(q, w, dt);
      break;
    case OrientationUpdate::exact:
      rotate_exact(q, w, dt);
      break;
  }
}

// (I1) u += h g, with h = (dt/2) / inertia: the half kick of v by f (h = dt/(2m)) or of
// omega by the torque (h = dt/(2I)); the stock fix's dtf / m and dtf / I
MEMBRANE_INLINE void half_kick(double u[3], const double g[3], double h)
{
  u[0] += h * g[0];
  u[1] += h * g[1];
  u[2] += h * g[2];
}

// (I2) x += dt v
MEMBRANE_INLINE void drift(double x[3], const double v[3], double dt)
{
  x[0] += dt * v[0];
  x[1] += dt * v[1];
  x[2] += dt * v[2];
}

}    // namespace membrane

#endif
