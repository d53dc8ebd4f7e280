/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: corotational beam bond, physics kernel.

   Header-only, no LAMMPS includes: plain numbers in, energy/forces/torques out.
   Physics: doc/design.rst, section "Beam", and doc/bond_membrane_beam.rst. Equation
   tags (B1)...(B9) below refer to the list in the comment block that follows.

   Conventions
   - Quaternion q = (w, x, y, z) rotates body to space: v_space = R(q) v_body.
     R is built with s = 2/|q|^2, so it is an exact rotation even when q has
     drifted from unit length (it must not be zero).
   - dx = x2 - x1 (minimum image already applied by the caller); end 1, end 2.
   - An end is rotated by q -> exp(eps/2) q (eps: small space-frame rotation
     vector); its torque is t = -dU/deps. Forces are f = -dU/dx.

   Formulation
   (B1) Reference, taken once: L0 = |dx|, e1 = dx/L0, z_a = R(q_a) (0,0,1),
        zm = z_1 + z_2, e3 = normalize(zm - (zm.e1) e1), e2 = e3 x e1,
        b_a = R(q_a)^T [e2, e3]. The mean z makes the reference stress-free
        even when the two body z-axes differ.
   (B2) Current: L = |dx|, e = dx/L; end frames u_a = R(q_a) b_a[0],
        v_a = R(q_a) b_a[1], t_a = u_a x v_a (the end's copy of the chord).
   (B3) Element frame (Battini-Pacoste): each end frame is carried onto the
        chord by the smallest rotation taking t_a to e,
        n_a = u_a - beta_a (t_a + e), beta_a = (u_a.e)/(1 + c_a), c_a = t_a.e;
        twist phi = atan2(e.(n_1 x n_2), n_1.n_2) + 2 pi k (exact angle; the
        winding k is the one closest to the bond's previous twist, kept by the
        caller, so phi grows continuously past pi); common section axes: n_1
        turned by phi/2 about e, m2 = (n_1 + n_2)/|n_1 + n_2| for |phi| < pi,
        m3 = e x m2.
   (B4) Bending: the rotation vector of the smallest rotation from e to t_a is
        psi_a = f_a (e x t_a), f_a = atan2(s_a, c_a)/s_a, s_a = |e x t_a|
        (log map: |psi_a| is the exact angle between t_a and the chord); its
        components in the element frame are, with p_a = t_a.m2, q_a = t_a.m3,
        theta_h,a = psi_a.m2 = -f_a q_a (about m2), theta_w,a = psi_a.m3 = f_a p_a.
        Evaluated from dot products only: with x_a = e.u_a, y_a = e.v_a,
        n_1.n_2 and e.(n_1 x n_2) follow from u1.u2, u1.t2, t1.u2, t1.t2, v1.u2,
        v1.t2; psi_a.n_a = f_a y_a, psi_a.w_a = -f_a x_a (w_a = e x n_a), turned
        by +-phi/2 onto m2, m3.
        To first order these are the sines e.v_a, -e.u_a (small angles), so the
        stiffness at rest is the linear beam's; they stay monotone and restoring up
        to a reversal of the chord (c_a -> -1); the twist at any angle.
   (B5) U = U_axial(s) + k_twist phi^2/2 + theta_h^T K_h theta_h/2
          + theta_w^T K_w theta_w/2,  s = L - L0.
        U_axial = k_axial s^2/2, or with a tether of length Lmax (R = Lmax - L0)
        and s > 0: U_axial = k_axial s^2 / (2 (1 - s^2/R^2)), axial force
        N = k_axial s/(1 - s^2/R^2)^2 (equal to k_axial s to 2 s^2/R^2, diverging
        at L = Lmax; the linear law for s <= 0). Under a load N near Lmax its
        stiffness grows as N^(3/2), not as N^2 as FENE's (-k R^2 ln(1 - s^2/R^2)/2)
        does: for EA = 5e3, R = 0.73 6x softer at N = 1e6, which explicit time steps need.
   (B6) Euler: K = EI/L0 [[4, 2], [2, 4]].
   (B7) Timoshenko: Phi = 12 EI/(kappa G A L0^2),
        K = EI/(L0 (1+Phi)) [[4+Phi, 2-Phi], [2-Phi, 4+Phi]].
   (B8) Gradient: reverse-mode chain rule through (B2)-(B4) to dU/de, dU/du_a,
        dU/dt_a; dU/dx2 = N e + (dU/de - (dU/de.e) e)/L = -dU/dx1; a body vector
        turns as delta a = eps x a, so dU/deps_a = t_a x dU/dt_a + u_a x dU/du_a.
   (B9) Section: A = w h, I_h = w h^3/12, I_w = h w^3/12, G = E/(2(1+nu)),
        J = a b^3 [1/3 - 0.21 (b/a)(1 - b^4/(12 a^4))], a = max(w,h),
        b = min(w,h) (Roark).
------------------------------------------------------------------------- */

#ifndef MEMBRANE_BEAM_KERNEL_H
#define MEMBRANE_BEAM_KERNEL_H

#include "membrane_kernel_defs.h"
#include "membrane_strain_kernel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

namespace membrane {

enum class BeamTheory { euler, timoshenko };

constexpr double kFrameDegenerateTol = 1.0e-8;    // |zm_perp| below this: fallback e3 (B1)
constexpr double kBendSeriesBelow = 1.0e-2;       // s/c below this: series for f_a (B4)

struct BeamSection {    // from E, nu, w, h (B9)
  double EA, GJ;
  double EI_h;       // I_h = w h^3/12: out-of-plane bending, rotation about e2
  double EI_w;       // I_w = h w^3/12: in-plane bending, rotation about e3
  double kappaGA;    // kappa G A, kappa = 5/6 (a rectangle, B7)
};

struct BeamStiffness {    // per bond, from section, L0, theory and tether
  double k_axial;         // EA/L0
  double k_twist;         // GJ/L0
  // Bending about e2 (h) and e3 (w): energy 0.5 [t1 t2] K [t1 t2]^T, K = [[diag, off], [off, diag]]
  double kh_diag, kh_off;
  double kw_diag, kw_off;
  double tether_inv_range_sq;    // 1/R^2, R = Lmax - L0 of (B5); 0: no tether, the linear law
};

struct BeamReference {
  double L0;
  double b1[2][3];    // reference e2, e3 in the end-1 body frame
  double b2[2][3];    // reference e2, e3 in the end-2 body frame
};

// What beam_reference() saw: whether e3 fell back to a Cartesian axis, and the
// smallest cosine between an end's body z axis and e3 (1 for a flat sheet made
// with body z along its normal).
struct BeamReferenceInfo {
  bool fallback;
  double min_cos_z;
};

struct BeamResult {
  double energy;
  double f1[3], f2[3];    // forces on end 1, end 2
  double t1[3], t2[3];    // torques on end 1, end 2 (space frame)
  double stretch;         // s = L - L0
  double strain;          // s/L0 (S1 of membrane_strain_kernel.h), in the lanes' vector loop
  double twist;           // phi (B3), radians, with its winding (keep it as the next twist_prev)
  double theta_h[2];      // out-of-plane bending angles at end 1, 2 (B4)
  double theta_w[2];      // in-plane bending angles at end 1, 2 (B4)
};

inline BeamSection beam_section(double E, double nu, double w, double h)
{
  const double G = E / (2.0 * (1.0 + nu));
  const double A = w * h;
  const double I_h = w * h * h * h / 12.0;
  const double I_w = h * w * w * w / 12.0;
  const double a = std::max(w, h), b = std::min(w, h);
  const double r = b / a;
  const double J = a * b * b * b * (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0));    // (B9)
  return {E * A, G * J, E * I_h, E * I_w, 5.0 / 6.0 * G * A};    // kappa = 5/6 (B7)
}

// Stiffness of one bond (B5)-(B7). Lmax > L0 sets a tether (B5); Lmax = 0: none.
inline BeamStiffness beam_stiffness(const BeamSection &sec, double L0, BeamTheory theory,
                                    double Lmax = 0.0)
{
  BeamStiffness k;
  k.k_axial = sec.EA / L0;
  k.k_twist = sec.GJ / L0;
  // (B7), and (B6) as its Phi = 0 (the same numbers: 4 and 2 scale exactly); a select, not a
  // branch, as beam_compute_lanes evaluates this per lane
  auto block = [&](double EI, double &diag, double &off) {
    const double Phi = theory == BeamTheory::timoshenko ? 12.0 * EI / (sec.kappaGA * L0 * L0)
                                                        : 0.0;    // (B7)
    const double c = EI / (L0 * (1.0 + Phi));
    diag = c * (4.0 + Phi);    // (B6) 4 EI/L0 at Phi = 0
    off = c * (2.0 - Phi);     // (B6) 2 EI/L0 at Phi = 0
  };
  block(sec.EI_h, k.kh_diag, k.kh_off);
  block(sec.EI_w, k.kw_diag, k.kw_off);
  const double R = Lmax - L0;    // (B5)
  k.tether_inv_range_sq = Lmax > 0.0 ? 1.0 / (R * R) : 0.0;
  return k;
}

// R(q), body to space, as a value: callers that meet one atom in several bonds
// build it once per atom and pass it to the Rotation overloads below.
struct Rotation {
  double m[3][3];
};

namespace detail {
  // R(q), body to space; s = 2/|q|^2 keeps R orthogonal for non-unit q.
  inline void quat_to_mat(const double q[4], double R[3][3])
  {
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double s = 2.0 / (w * w + x * x + y * y + z * z);
    const double xs = x * s, ys = y * s, zs = z * s;
    const double wx = w * xs, wy = w * ys, wz = w * zs;
    const double xx = x * xs, xy = x * ys, xz = x * zs;
    const double yy = y * ys, yz = y * zs, zz = z * zs;
    R[0][0] = 1.0 - (yy + zz);
    R[0][1] = xy - wz;
    R[0][2] = xz + wy;
    R[1][0] = xy + wz;
    R[1][1] = 1.0 - (xx + zz);
    R[1][2] = yz - wx;
    R[2][0] = xz - wy;
    R[2][1] = yz + wx;
    R[2][2] = 1.0 - (xx + yy);
  }
  inline void mat_vec(const double R[3][3], const double v[3], double out[3])
  {
    out[0] = R[0][0] * v[0] + R[0][1] * v[1] + R[0][2] * v[2];
    out[1] = R[1][0] * v[0] + R[1][1] * v[1] + R[1][2] * v[2];
    out[2] = R[2][0] * v[0] + R[2][1] * v[1] + R[2][2] * v[2];
  }
  inline void mat_T_vec(const double R[3][3], const double v[3], double out[3])
  {
    out[0] = R[0][0] * v[0] + R[1][0] * v[1] + R[2][0] * v[2];
    out[1] = R[0][1] * v[0] + R[1][1] * v[1] + R[2][1] * v[2];
    out[2] = R[0][2] * v[0] + R[1][2] * v[1] + R[2][2] * v[2];
  }

  // atan2(y, x) in [-pi, pi], to 2 ulp, without branches (the beam evaluates three per
  // bond, with signs that a crumple makes unpredictable): the ratio of the smaller to
  // the larger of |x|, |y| is reduced to |r| <= tan(pi/8) by one division, then the
  // (4,5) rational approximation of Cephes atan.c (S. L. Moshier), valid to 1e-16
  // for |r| <= 0.66; checked against std::atan2 in the unit tests.
  MEMBRANE_INLINE double atan2_fast(double y, double x)
  {
    constexpr double kTanPiOver8 = 0.41421356237309504880;
    constexpr double P0 = -8.750608600031904122785e-1, P1 = -1.615753718733365076637e1,
                     P2 = -7.500855792314704667340e1, P3 = -1.228866684490136173410e2,
                     P4 = -6.485021904942025371773e1;
    constexpr double Q0 = 2.485846490142306297962e1, Q1 = 1.650270098316988542046e2,
                     Q2 = 4.328810604912902668951e2, Q3 = 4.853903996359136964868e2,
                     Q4 = 1.945506571482613964425e2;
    const double ax = std::fabs(x), ay = std::fabs(y);
    const double mn = std::min(ax, ay), mx = std::max(ax, ay);
    const bool big = mn > kTanPiOver8 * mx;    // ratio past tan(pi/8): use (t - 1)/(t + 1)
    const double num = big ? mn - mx : mn, den = big ? mx + mn : mx;
    const double r = num / (den > 0.0 ? den : 1.0);    // 0/0 -> 0: num = 0 there
    const double z = r * r;
    const double pz = (((P0 * z + P1) * z + P2) * z + P3) * z + P4;
    const double qz = ((((z + Q0) * z + Q1) * z + Q2) * z + Q3) * z + Q4;
    double a = (big ? kPi / 4 : 0.0) + (r * (z * pz / qz) + r);    // atan(mn/mx)
    a = ay > ax ? kPi / 2 - a : a;
    a = x < 0.0 ? kPi - a : a;
    return y < 0.0 ? -a : a;
  }

  // The integer nearest to x (ties to even) for |x| < 2^51, as std::nearbyint in the
  // default rounding mode: adding and removing 1.5 * 2^52 drops the fraction. Plain
  // arithmetic, so it vectorises on every x86-64 (nearbyint needs SSE4.1).
  MEMBRANE_INLINE double round_to_integer(double x)
  {
    constexpr double kShift = 6755399441055744.0;    // 1.5 * 2^52
    return (x + kShift) - kShift;
  }

  // f = atan2(s, c)/s and g = (c - f)/s^2 of (B4) for s^2 + c^2 = 1 (unit t_a and e,
  // to round-off): df/dc = -1, df/ds = g s. Both are smooth at s = 0; below
  // kBendSeriesBelow (s/c) they come from their series in x = s/c (truncation below
  // 1e-16 relative; written for s^2 + c^2 = 1 + x^2 c^2 exactly, the same to round-off).
  // Both forms are evaluated and one is selected (no branch: beam_compute_lanes runs
  // this on several bonds at once); one reciprocal serves both, 1/c or 1/s.
  MEMBRANE_INLINE void bend_factor(double s, double c, double &f, double &g)
  {
    const bool series = c > 0.0 && s < kBendSeriesBelow * c;
    const double inv = 1.0 / (series ? c : s);    // 1/c (series) or 1/s
    const double x = s * inv, x2 = x * x;
    const double f_series =
        inv * (1.0 + x2 * (-1.0 / 3.0 + x2 * (1.0 / 5.0 + x2 * (-1.0 / 7.0 + x2 / 9.0))));
    const double g_series =
        inv * inv * inv * (-2.0 / 3.0 + x2 * (4.0 / 5.0 + x2 * (-6.0 / 7.0 + x2 * 8.0 / 9.0)));
    const double f_exact = atan2_fast(s, c) * inv;
    const double g_exact = (c - f_exact) * inv * inv;
    f = series ? f_series : f_exact;
    g = series ? g_series : g_exact;
  }

  // (B5): axial energy and N = dU/ds; requires s < R = Lmax - L0 when there is a tether. Without
  // a tether (tether_inv_range_sq = 0) and in compression g = 1: the linear law, exactly.
  MEMBRANE_INLINE void axial_law(double s, const BeamStiffness &k, double &U, double &N)
  {
    const double sp = std::max(s, 0.0);
    const double y2 = sp * sp * k.tether_inv_range_sq;    // s^2/R^2 in tension
    const double g = 1.0 / (1.0 - y2);
    U = 0.5 * k.k_axial * s * s * g;
    N = k.k_axial * s * g * g;
  }

  // Chord, end frames and the exact measures (B2)-(B4), as functions of twelve dot
  // products of e, t_a, u_a, v_a (B3), with the intermediates the gradient (B8) needs.
  struct BeamKinematics {
    double L, inv_L, e[3];
    double t[2][3], u[2][3], v[2][3];    // end frames (B2)
    double x[2], y[2], c[2];             // e.u_a, e.v_a, e.t_a
    double uu, ut, tu, tt, vu, vt;       // u1.u2, u1.t2, t1.u2, t1.t2, v1.u2, v1.t2
    double ip[2], beta[2], gamma1;       // 1/(1 + c_a), beta_a, gamma_1 (B3)
    double C, S, ch, sh, phi;            // twist: cos, sin (S^2 + C^2 = 1), cos and sin of phi/2
    double f[2], g[2], a[2], b[2];       // bending (B4)
    double s, th[2], tw[2];
  };

  MEMBRANE_INLINE void beam_kinematics(const double dx[3], const Rotation &R1, const Rotation &R2,
                                       const BeamReference &ref, double twist_prev,
                                       BeamKinematics &k)
  {
    mat_vec(R1.m, ref.b1[0], k.u[0]);
    mat_vec(R1.m, ref.b1[1], k.v[0]);
    cross3(k.u[0], k.v[0], k.t[0]);
    mat_vec(R2.m, ref.b2[0], k.u[1]);
    mat_vec(R2.m, ref.b2[1], k.v[1]);
    cross3(k.u[1], k.v[1], k.t[1]);
    k.L = std::sqrt(dot3(dx, dx));
    k.inv_L = 1.0 / k.L;
    for (int i = 0; i < 3; ++i) k.e[i] = dx[i] * k.inv_L;
    k.s = k.L - ref.L0;

    for (int a = 0; a < 2; ++a) {
      k.x[a] = dot3(k.e, k.u[a]);
      k.y[a] = dot3(k.e, k.v[a]);
      k.c[a] = dot3(k.e, k.t[a]);
      k.ip[a] = 1.0 / (1.0 + k.c[a]);
      k.beta[a] = k.x[a] * k.ip[a];
    }
    k.gamma1 = k.y[0] * k.ip[0];
    k.uu = dot3(k.u[0], k.u[1]);
    k.ut = dot3(k.u[0], k.t[1]);
    k.tu = dot3(k.t[0], k.u[1]);
    k.tt = dot3(k.t[0], k.t[1]);
    k.vu = dot3(k.v[0], k.u[1]);
    k.vt = dot3(k.v[0], k.t[1]);

    // (B3) twist: C = n_1.n_2, S = e.(n_1 x n_2) = w_1.n_2; half angle for the bisector
    const double tt1 = k.tt - 1.0;
    k.C = k.uu - k.beta[1] * k.ut - k.beta[0] * k.tu + k.beta[0] * k.beta[1] * tt1;
    k.S = k.vu - k.beta[1] * k.vt - k.gamma1 * k.tu + k.gamma1 * k.beta[1] * tt1;
    // half angle of the principal value (n_a unit: S^2 + C^2 = 1), from the better
    // conditioned of cos and sin: the larger of |cos(phi/2)|, |sin(phi/2)| is
    // sqrt((1 + |C|)/2), the other follows from S = 2 sin cos
    const bool cos_larger = k.C >= 0.0;
    const double big = std::sqrt(0.5 * (1.0 + std::fabs(k.C))), small = 0.5 * k.S / big;
    k.ch = cos_larger ? big : std::fabs(small);
    k.sh = cos_larger ? small : std::copysign(big, k.S);
    // then the winding closest to the previous twist; an odd one moves phi/2 by pi
    const double raw = atan2_fast(k.S, k.C);
    const double turns = round_to_integer((twist_prev - raw) * (1 / (2 * kPi)));
    k.phi = raw + 2 * kPi * turns;
    const double half_turns = 0.5 * turns;    // exact: turns is an integer
    const double sign = round_to_integer(half_turns) == half_turns ? 1.0 : -1.0;
    k.ch *= sign;
    k.sh *= sign;

    // (B4) own-frame components of psi_a, then turned by +-phi/2 onto the bisector
    for (int a = 0; a < 2; ++a) {
      const double sa = std::sqrt(k.x[a] * k.x[a] + k.y[a] * k.y[a]);
      bend_factor(sa, k.c[a], k.f[a], k.g[a]);
      k.a[a] = k.f[a] * k.y[a];
      k.b[a] = -k.f[a] * k.x[a];
    }
    k.th[0] = k.ch * k.a[0] + k.sh * k.b[0];
    k.tw[0] = k.ch * k.b[0] - k.sh * k.a[0];
    k.th[1] = k.ch * k.a[1] - k.sh * k.b[1];
    k.tw[1] = k.ch * k.b[1] + k.sh * k.a[1];
  }

  // The generalised strains of (B5): stretch s, twist phi, bending angles theta_h, theta_w
  // at the two ends (B4). The elastic beam's are those of the kinematics; an elasto-plastic
  // beam's elastic strains are the kinematics' less the plastic ones (P1 of
  // membrane_plastic_kernel.h).
  struct BeamStrains {
    double s, phi, th[2], tw[2];
  };
  MEMBRANE_INLINE BeamStrains strains_of(const BeamKinematics &kin)
  {
    return {kin.s, kin.phi, {kin.th[0], kin.th[1]}, {kin.tw[0], kin.tw[1]}};
  }

  // Twist and bending energy of the strains e and the generalised moments dU/de (B5)-(B7).
  struct BeamMoments {
    double Mt, Mh[2], Mw[2];
  };
  MEMBRANE_INLINE double elastic_moments(const BeamStrains &e, const BeamStiffness &k,
                                         BeamMoments &M)
  {
    M.Mt = k.k_twist * e.phi;
    M.Mh[0] = k.kh_diag * e.th[0] + k.kh_off * e.th[1];
    M.Mh[1] = k.kh_off * e.th[0] + k.kh_diag * e.th[1];
    M.Mw[0] = k.kw_diag * e.tw[0] + k.kw_off * e.tw[1];
    M.Mw[1] = k.kw_off * e.tw[0] + k.kw_diag * e.tw[1];
    return 0.5 *
        (M.Mt * e.phi + M.Mh[0] * e.th[0] + M.Mh[1] * e.th[1] + M.Mw[0] * e.tw[0] +
         M.Mw[1] * e.tw[1]);
  }

  // The measures of the kinematics into a result (B3), (B4).
  MEMBRANE_INLINE void store_measures(const BeamKinematics &kin, double L0, BeamResult &r)
  {
    r.stretch = kin.s;
    r.strain = axial_strain(kin.s, L0);
    r.twist = kin.phi;
    for (int a = 0; a < 2; ++a) {
      r.theta_h[a] = kin.th[a];
      r.theta_w[a] = kin.tw[a];
    }
  }

  // Forces and torques of the generalised forces N = dU/ds and M = dU/d(phi, theta) (B8):
  // the adjoint pass through (B4), (B3), (B2); it reads the kinematics' intermediates, not
  // their strains, so it serves any energy of the strains.
  MEMBRANE_INLINE void beam_gradient(const BeamKinematics &kin, const BeamMoments &M, double N,
                                     BeamResult &r);
}    // namespace detail

// R(q) of an end (B2); q must be non-zero.
MEMBRANE_INLINE Rotation beam_rotation(const double q[4])
{
  Rotation R;
  detail::quat_to_mat(q, R.m);
  return R;
}

// (B1). Returns false if degenerate: zero (or non-finite) length, or a zero or
// non-finite quaternion. If zm has no part perpendicular to e1 (z_1 = -z_2, or
// both along the bond), e3 falls back to the Cartesian axis least aligned with e1
// (lowest index on ties) made perpendicular to e1: deterministic, and any e3
// perpendicular to e1 gives a stress-free reference. `info`, if given, says
// whether the fallback was used and how far the body z axes are from e3.
inline bool beam_reference(const double dx[3], const double q1[4], const double q2[4],
                           BeamReference &ref, BeamReferenceInfo *info = nullptr)
{
  using namespace detail;
  const double L = std::sqrt(dot3(dx, dx));
  if (!(L > 0.0) || !std::isfinite(L)) return false;
  const double qq1 = q1[0] * q1[0] + q1[1] * q1[1] + q1[2] * q1[2] + q1[3] * q1[3];
  const double qq2 = q2[0] * q2[0] + q2[1] * q2[1] + q2[2] * q2[2] + q2[3] * q2[3];
  if (!(qq1 > 0.0) || !std::isfinite(qq1) || !(qq2 > 0.0) || !std::isfinite(qq2)) return false;

  const double e1[3] = {dx[0] / L, dx[1] / L, dx[2] / L};
  double R1[3][3], R2[3][3];
  quat_to_mat(q1, R1);
  quat_to_mat(q2, R2);
  double p[3] = {R1[0][2] + R2[0][2], R1[1][2] + R2[1][2], R1[2][2] + R2[2][2]};    // zm
  double pe = dot3(p, e1);
  for (int i = 0; i < 3; ++i) p[i] -= pe * e1[i];
  double n = std::sqrt(dot3(p, p));
  const bool fallback = !(n > kFrameDegenerateTol);
  if (fallback) {    // least aligned Cartesian axis
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::fabs(e1[i]) < std::fabs(e1[k])) k = i;
    for (int i = 0; i < 3; ++i) p[i] = (i == k ? 1.0 : 0.0) - e1[k] * e1[i];
    n = std::sqrt(dot3(p, p));    // >= sqrt(2/3)
  }
  const double e3[3] = {p[0] / n, p[1] / n, p[2] / n};
  double e2[3];
  cross3(e3, e1, e2);

  ref.L0 = L;
  mat_T_vec(R1, e2, ref.b1[0]);
  mat_T_vec(R1, e3, ref.b1[1]);
  mat_T_vec(R2, e2, ref.b2[0]);
  mat_T_vec(R2, e3, ref.b2[1]);
  if (info) {
    info->fallback = fallback;
    info->min_cos_z = std::min(R1[0][2] * e3[0] + R1[1][2] * e3[1] + R1[2][2] * e3[2],
                               R2[0][2] * e3[0] + R2[1][2] * e3[1] + R2[2][2] * e3[2]);
  }
  return true;
}

// Energy only (B5); same inputs and preconditions as beam_compute.
MEMBRANE_INLINE double beam_energy(const double dx[3], const Rotation &R1, const Rotation &R2,
                                   const BeamReference &ref, const BeamStiffness &k,
                                   double twist_prev = 0.0)
{
  detail::BeamKinematics kin;
  detail::beam_kinematics(dx, R1, R2, ref, twist_prev, kin);
  detail::BeamMoments M;
  double U_axial, N;
  detail::axial_law(kin.s, k, U_axial, N);
  return U_axial + detail::elastic_moments(detail::strains_of(kin), k, M);
}

MEMBRANE_INLINE double beam_energy(const double dx[3], const double q1[4], const double q2[4],
                                   const BeamReference &ref, const BeamStiffness &k,
                                   double twist_prev = 0.0)
{
  return beam_energy(dx, beam_rotation(q1), beam_rotation(q2), ref, k, twist_prev);
}

// Energy, forces and torques: the exact gradient of (B5) by (B8).
// Preconditions (the result is not finite otherwise; the caller checks): |dx| > 0,
// no end turned by pi against the chord (c_a > -1), and s < Lmax - L0 when there is
// a tether. R1, R2 are beam_rotation() of the ends' quaternions; twist_prev is the
// bond's twist at its previous evaluation (0 at the reference), which picks the winding
// (B3): the caller keeps r.twist for the next call.
MEMBRANE_INLINE void beam_compute(const double dx[3], const Rotation &R1, const Rotation &R2,
                                  const BeamReference &ref, const BeamStiffness &k, BeamResult &r,
                                  double twist_prev = 0.0)
{
  using namespace detail;
  BeamKinematics kin;
  beam_kinematics(dx, R1, R2, ref, twist_prev, kin);
  BeamMoments M;
  double U_axial, N;
  axial_law(kin.s, k, U_axial, N);
  r.energy = U_axial + elastic_moments(strains_of(kin), k, M);
  store_measures(kin, ref.L0, r);
  beam_gradient(kin, M, N, r);
}

MEMBRANE_INLINE void detail::beam_gradient(const BeamKinematics &kin, const BeamMoments &M,
                                           double N, BeamResult &r)
{
  // (B8) adjoints (dU/d.) of the scalars, back through (B4), (B3).
  const double ch = kin.ch, sh = kin.sh;
  double a_b[2], b_b[2];
  a_b[0] = M.Mh[0] * ch - M.Mw[0] * sh;
  b_b[0] = M.Mh[0] * sh + M.Mw[0] * ch;
  a_b[1] = M.Mh[1] * ch + M.Mw[1] * sh;
  b_b[1] = -M.Mh[1] * sh + M.Mw[1] * ch;
  const double ch_b =
      M.Mh[0] * kin.a[0] + M.Mw[0] * kin.b[0] + M.Mh[1] * kin.a[1] + M.Mw[1] * kin.b[1];
  const double sh_b =
      M.Mh[0] * kin.b[0] - M.Mw[0] * kin.a[0] - M.Mh[1] * kin.b[1] + M.Mw[1] * kin.a[1];
  double x_b[2], y_b[2], c_b[2];
  for (int a = 0; a < 2; ++a) {    // a = f y, b = -f x, f(s(x, y), c)
    const double f_b = a_b[a] * kin.y[a] - b_b[a] * kin.x[a];
    const double fg = f_b * kin.g[a];
    x_b[a] = -b_b[a] * kin.f[a] + fg * kin.x[a];
    y_b[a] = a_b[a] * kin.f[a] + fg * kin.y[a];
    c_b[a] = -f_b;    // df/dc = -1
  }
  // ch = cos(phi/2), sh = sin(phi/2), phi = atan2(S, C)
  const double phi_b = M.Mt - 0.5 * sh * ch_b + 0.5 * ch * sh_b;
  const double S_b = phi_b * kin.C, C_b = -phi_b * kin.S;    // S^2 + C^2 = 1
  const double tt1 = kin.tt - 1.0, b1 = kin.beta[0], b2 = kin.beta[1], g1 = kin.gamma1;
  const double uu_b = C_b, ut_b = -C_b * b2, tu_b = -C_b * b1 - S_b * g1;
  const double tt_b = (C_b * b1 + S_b * g1) * b2, vu_b = S_b, vt_b = -S_b * b2;
  const double beta1_b = C_b * (b2 * tt1 - kin.tu);
  const double beta2_b = C_b * (b1 * tt1 - kin.ut) + S_b * (g1 * tt1 - kin.vt);
  const double gamma1_b = S_b * (b2 * tt1 - kin.tu);
  x_b[0] += beta1_b * kin.ip[0];    // beta_a = x_a/(1 + c_a), gamma_1 = y_1/(1 + c_1)
  x_b[1] += beta2_b * kin.ip[1];
  y_b[0] += gamma1_b * kin.ip[0];
  c_b[0] -= (beta1_b * b1 + gamma1_b * g1) * kin.ip[0];
  c_b[1] -= beta2_b * b2 * kin.ip[1];

  // Back to the vectors: every scalar is a dot product. With the end-1 combinations
  // A_a = x_b u_a + y_b v_a + c_b t_a (the scalars that pair end a with e) and
  // B = uu_b u1 + vu_b v1 + tu_b t1, D = ut_b u1 + vt_b v1 + tt_b t1 (those that pair
  // end 1 with u2, t2): dU/de = A_1 + A_2, and with W = B x u2 + D x t2 the torques
  // -(t x t_b + u x u_b + v x v_b) of the two ends are -A_1 x e - W and -A_2 x e + W.
  const double *e = kin.e;
  const double(*t)[3] = kin.t, (*u)[3] = kin.u, (*v)[3] = kin.v;
  double A[2][3], B[3], D[3], e_b[3];
  for (int i = 0; i < 3; ++i) {
    for (int a = 0; a < 2; ++a) A[a][i] = x_b[a] * u[a][i] + y_b[a] * v[a][i] + c_b[a] * t[a][i];
    B[i] = uu_b * u[0][i] + vu_b * v[0][i] + tu_b * t[0][i];
    D[i] = ut_b * u[0][i] + vt_b * v[0][i] + tt_b * t[0][i];
    e_b[i] = A[0][i] + A[1][i];
  }

  // dU/dx2 = N e + (e_b - (e_b.e) e)/L; f2 = -dU/dx2, f1 = -f2.
  const double ee = dot3(e_b, e);
  for (int i = 0; i < 3; ++i) {
    const double dUdx2 = N * e[i] + (e_b[i] - ee * e[i]) * kin.inv_L;
    r.f2[i] = -dUdx2;
    r.f1[i] = dUdx2;
  }
  double W[3], Wt[3], A1e[3], A2e[3];
  cross3(B, u[1], W);
  cross3(D, t[1], Wt);
  cross3(A[0], e, A1e);
  cross3(A[1], e, A2e);
  for (int i = 0; i < 3; ++i) {
    W[i] += Wt[i];
    r.t1[i] = -A1e[i] - W[i];
    r.t2[i] = -A2e[i] + W[i];
  }
}

MEMBRANE_INLINE void beam_compute(const double dx[3], const double q1[4], const double q2[4],
                                  const BeamReference &ref, const BeamStiffness &k, BeamResult &r,
                                  double twist_prev = 0.0)
{
  beam_compute(dx, beam_rotation(q1), beam_rotation(q2), ref, k, r, twist_prev);
}

// What a bond keeps between steps, as one row of doubles (the style keeps it in fix
// BOND_HISTORY, restart files store the row as it is): its reference (B1) and its twist
// at the last evaluation, which carries the winding (B3). This struct is the layout; the
// offsets are taken from it, and the asserts pin it to the rows of existing restart files
// (L0, e2 and e3 in the body frame of end 1, the same for end 2, the twist).
struct BeamHistory {
  BeamReference ref;
  double twist;
};
constexpr int kBeamHistorySize = sizeof(BeamHistory) / sizeof(double);
constexpr int kBeamHistoryL0 = offsetof(BeamHistory, ref.L0) / sizeof(double);
constexpr int kBeamHistoryTwist = offsetof(BeamHistory, twist) / sizeof(double);
static_assert(std::is_standard_layout<BeamHistory>::value &&
                  std::is_trivially_copyable<BeamHistory>::value,
              "BeamHistory is copied to and from rows of doubles");
static_assert(kBeamHistorySize == 14 && kBeamHistoryL0 == 0 &&
                  offsetof(BeamHistory, ref.b1) == 1 * sizeof(double) &&
                  offsetof(BeamHistory, ref.b2) == 7 * sizeof(double) && kBeamHistoryTwist == 13,
              "the history row of restart files: L0, b1, b2, twist");

inline BeamHistory beam_history_load(const double *row)
{
  BeamHistory h;
  std::memcpy(&h, row, sizeof h);
  return h;
}
inline void beam_history_store(const BeamHistory &h, double *row)
{
  std::memcpy(row, &h, sizeof h);
}

// Bonds in lanes: beam_compute on kBeamLanes bonds at once. Each bond's inputs and result
// are one column (lane) of the arrays of BeamLanes (structure of arrays); beam_compute_lanes
// runs the scalar beam_compute above on every lane in one loop, which the compiler
// vectorises (every branch of the kernel is a select; it needs -fno-math-errno and
// -fno-trapping-math, which src/MEMBRANE/CMakeLists.txt sets for the kernels' users). It is
// the same code as the scalar kernel; the unit tests compare the two.
constexpr int kBeamLanes = 8;

// What a bond's stiffness is made from (B5)-(B9): its type's section and tether length
// (0: no tether).
struct BeamCoefficients {
  BeamSection section;
  double Lmax;
};

namespace detail {
  template <class T> constexpr int doubles_in()
  {
    static_assert(std::is_trivially_copyable<T>::value && sizeof(T) % sizeof(double) == 0,
                  "a lane column holds a struct of doubles");
    return sizeof(T) / sizeof(double);
  }
  template <class T> using LaneColumns = double[doubles_in<T>()][kBeamLanes];

  // The copies into and out of a lane, written out double by double (a pack expansion of
  // memcpy's, which the compiler turns into plain loads and stores), so that the loop over
  // the lanes has no inner loop left and vectorises.
  template <class T> using LaneIndex = std::make_index_sequence<doubles_in<T>()>;
  template <class T, std::size_t... c>
  MEMBRANE_INLINE void put_lane(const T &v, LaneColumns<T> &cols, int l, std::index_sequence<c...>)
  {
    const unsigned char *bytes = reinterpret_cast<const unsigned char *>(&v);
    (std::memcpy(&cols[c][l], bytes + c * sizeof(double), sizeof(double)), ...);
  }
  template <class T, std::size_t... c>
  MEMBRANE_INLINE void take_lane(T &v, const LaneColumns<T> &cols, int l, std::index_sequence<c...>)
  {
    unsigned char *bytes = reinterpret_cast<unsigned char *>(&v);
    (std::memcpy(bytes + c * sizeof(double), &cols[c][l], sizeof(double)), ...);
  }
  template <class T> MEMBRANE_INLINE void put_lane(const T &v, LaneColumns<T> &cols, int l)
  {
    put_lane(v, cols, l, LaneIndex<T>{});
  }
  // lane l of T's columns from a row of doubles laid out as T
  template <class T, std::size_t... c>
  MEMBRANE_INLINE void put_row(const double *row, LaneColumns<T> &cols, int l,
                               std::index_sequence<c...>)
  {
    ((cols[c][l] = row[c]), ...);
  }
  template <class T> MEMBRANE_INLINE void put_row(const double *row, LaneColumns<T> &cols, int l)
  {
    put_row<T>(row, cols, l, LaneIndex<T>{});
  }
  template <class T> MEMBRANE_INLINE T take_lane(const LaneColumns<T> &cols, int l)
  {
    T v;
    take_lane(v, cols, l, LaneIndex<T>{});
    return v;
  }
  template <class T> MEMBRANE_INLINE void copy_lane(LaneColumns<T> &cols, int from, int to)
  {
    put_lane(take_lane<T>(cols, from), cols, to);
  }
}    // namespace detail

struct BeamLanes {
  using Vec3 = std::array<double, 3>;
  using Quat = std::array<double, 4>;
  detail::LaneColumns<Vec3> dx;
  detail::LaneColumns<Quat> q1, q2;
  detail::LaneColumns<BeamHistory> history;
  detail::LaneColumns<BeamCoefficients> coefficients;
  detail::LaneColumns<BeamResult> result;

  // Lane l: the inputs of beam_compute (dx, the ends' quaternions), the bond's history row
  // (kBeamHistorySize doubles: the reference and twist_prev) and its type's coefficients
  // (beam_stiffness() runs in the lane, B5-B7).
  MEMBRANE_INLINE void set(int l, const double *d, const double *quat1, const double *quat2,
                           const double *history_row, const BeamCoefficients &c)
  {
    detail::put_row<Vec3>(d, dx, l);
    detail::put_row<Quat>(quat1, q1, l);
    detail::put_row<Quat>(quat2, q2, l);
    detail::put_row<BeamHistory>(history_row, history, l);
    detail::put_lane(c, coefficients, l);
  }
  // Lanes count.. repeat lane 0 (a full block is evaluated; their results are not used).
  MEMBRANE_INLINE void pad(int count)
  {
    for (int l = count; l < kBeamLanes; ++l) {
      detail::copy_lane<Vec3>(dx, 0, l);
      detail::copy_lane<Quat>(q1, 0, l);
      detail::copy_lane<Quat>(q2, 0, l);
      detail::copy_lane<BeamHistory>(history, 0, l);
      detail::copy_lane<BeamCoefficients>(coefficients, 0, l);
    }
  }
  MEMBRANE_INLINE BeamResult get(int l) const { return detail::take_lane<BeamResult>(result, l); }
};

// The loop over the lanes of beam_compute_lanes and beam_compute_plastic_lanes
// (membrane_plastic_kernel.h): lane l's inputs taken from their columns, its stiffness
// beam_stiffness(section, L0, theory, Lmax) (B5)-(B9), kernel(b, l, dx, q1, q2, history,
// stiffness, result) (a functor whose operator() is MEMBRANE_INLINE, so that the loop stays one
// vectorised loop in every clone of its caller), and the result put back in its column.
template <class Lanes, class LaneKernel>
MEMBRANE_INLINE void beam_lanes_loop(Lanes &b, BeamTheory theory, const LaneKernel &kernel)
{
  for (int l = 0; l < kBeamLanes; ++l) {
    const BeamLanes::Vec3 dx = detail::take_lane<BeamLanes::Vec3>(b.dx, l);
    const BeamLanes::Quat q1 = detail::take_lane<BeamLanes::Quat>(b.q1, l);
    const BeamLanes::Quat q2 = detail::take_lane<BeamLanes::Quat>(b.q2, l);
    const BeamHistory h = detail::take_lane<BeamHistory>(b.history, l);
    const BeamCoefficients c = detail::take_lane<BeamCoefficients>(b.coefficients, l);
    const BeamStiffness k = beam_stiffness(c.section, h.ref.L0, theory, c.Lmax);
    BeamResult r;
    kernel(b, l, dx, q1, q2, h, k, r);
    detail::put_lane(r, b.result, l);
  }
}

namespace detail {
  // one elastic lane: beam_compute with the history row's twist as twist_prev
  struct ElasticLaneKernel {
    MEMBRANE_INLINE void operator()(BeamLanes &, int, const BeamLanes::Vec3 &dx,
                                    const BeamLanes::Quat &q1, const BeamLanes::Quat &q2,
                                    const BeamHistory &h, const BeamStiffness &k,
                                    BeamResult &r) const
    {
      beam_compute(dx.data(), q1.data(), q2.data(), h.ref, k, r, h.twist);
    }
  };
}    // namespace detail

// beam_compute on every lane of b: result(l) is beam_compute of the inputs set(l, ...), with
// the stiffness beam_stiffness(section, L0, theory, Lmax) and the twist of the history row as
// twist_prev. Same preconditions per lane (and Lmax > L0 where there is a tether).
MEMBRANE_INLINE void beam_compute_lanes(BeamLanes &b, BeamTheory theory)
{
  beam_lanes_loop(b, theory, detail::ElasticLaneKernel{});
}

}    // namespace membrane

#endif
