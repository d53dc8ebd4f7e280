/* -*- c++ -*- ----------------------------------------------------------
   MEMBRANE package: corotational beam bond, physics kernel.

   Header-only, no LAMMPS includes: plain numbers in, energy/forces/torques out.
   Physics: /work/shared/DESIGN.md, section "Beam". Equation tags (B1)...(B9)
   below refer to the list in the comment block that follows.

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
   (B2) Current: L = |dx|, e = dx/L, a_a2 = R(q_a) b_a[0], a_a3 = R(q_a) b_a[1].
   (B3) Measures (dot products of current vectors: exactly objective; they are
        the sines of the end rotations relative to the chord):
        s = L - L0;  theta_h,a = e.a_a3 (about e2);  theta_w,a = -e.a_a2 (about
        e3);  phi = (a_22.a_13 - a_23.a_12)/2 (twist about the chord).
   (B4) U = k_axial s^2/2 + k_twist phi^2/2 + theta_h^T K_h theta_h/2
          + theta_w^T K_w theta_w/2.
   (B5) Euler: K = EI/L0 [[4, 2], [2, 4]].
   (B6) Timoshenko: Phi = 12 EI/(kappa G A L0^2),
        K = EI/(L0 (1+Phi)) [[4+Phi, 2-Phi], [2-Phi, 4+Phi]].
   (B7) dL/dx2 = e = -dL/dx1;  d(e.v)/dx2 = (v - (e.v) e)/L = -d(e.v)/dx1.
   (B8) Rotating end a: delta a = eps x a, so d(u.a)/deps_a = a x u.
   (B9) Section: A = w h, I_h = w h^3/12, I_w = h w^3/12, G = E/(2(1+nu)),
        J = a b^3 [1/3 - 0.21 (b/a)(1 - b^4/(12 a^4))], a = max(w,h),
        b = min(w,h) (Roark).
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_BEAM_KERNEL_H
#define LMP_MEMBRANE_BEAM_KERNEL_H

#include <algorithm>
#include <cmath>

// Hot-path functions are forced inline: at -O2 g++ 12 otherwise keeps them out of
// line, which costs ~10 % per bond (measured).
#if defined(__GNUC__)
#define MEMBRANE_BEAM_INLINE inline __attribute__((always_inline))
#else
#define MEMBRANE_BEAM_INLINE inline
#endif

namespace membrane {

enum class BeamTheory { euler, timoshenko };

constexpr double kTimoshenkoShearFactor = 5.0 / 6.0;    // kappa for a rectangle (B6)
constexpr double kRoarkTorsionCoeff = 0.21;             // (B9)
constexpr double kRoarkTorsionQuarticDenom = 12.0;      // (B9): 1 - b^4/(12 a^4)
constexpr double kBendingDiagEuler = 4.0;               // (B5)
constexpr double kBendingOffEuler = 2.0;                // (B5)
constexpr double kTimoshenkoPhiCoeff = 12.0;            // (B6): Phi = 12 EI/(kappa G A L0^2)
constexpr double kFrameDegenerateTol = 1.0e-8;          // |zm_perp| below this: fallback e3 (B1)

struct BeamSection {    // from E, nu, w, h (B9)
  double EA, GJ;
  double EI_h;       // I_h = w h^3/12: out-of-plane bending, rotation about e2
  double EI_w;       // I_w = h w^3/12: in-plane bending, rotation about e3
  double kappaGA;    // kappa G A, kappa = kTimoshenkoShearFactor
};

struct BeamStiffness {    // per bond, from section, L0 and theory
  double k_axial;         // EA/L0
  double k_twist;         // GJ/L0
  // Bending about e2 (h) and e3 (w): energy 0.5 [t1 t2] K [t1 t2]^T, K = [[diag, off], [off, diag]]
  double kh_diag, kh_off;
  double kw_diag, kw_off;
};

struct BeamReference {
  double L0;
  double b1[2][3];    // reference e2, e3 in the end-1 body frame
  double b2[2][3];    // reference e2, e3 in the end-2 body frame
};

struct BeamResult {
  double energy;
  double f1[3], f2[3];    // forces on end 1, end 2
  double t1[3], t2[3];    // torques on end 1, end 2 (space frame)
  double stretch;         // L - L0
  double twist;           // phi
  double theta_h[2];      // out-of-plane bending measures at end 1, 2
  double theta_w[2];      // in-plane bending measures at end 1, 2
};

inline BeamSection beam_section(double E, double nu, double w, double h)
{
  const double G = E / (2.0 * (1.0 + nu));
  const double A = w * h;
  const double I_h = w * h * h * h / 12.0;
  const double I_w = h * w * w * w / 12.0;
  const double a = std::max(w, h), b = std::min(w, h);
  const double r = b / a;
  const double J = a * b * b * b *
      (1.0 / 3.0 - kRoarkTorsionCoeff * r * (1.0 - r * r * r * r / kRoarkTorsionQuarticDenom));
  return {E * A, G * J, E * I_h, E * I_w, kTimoshenkoShearFactor * G * A};
}

inline BeamStiffness beam_stiffness(const BeamSection &sec, double L0, BeamTheory theory)
{
  BeamStiffness k;
  k.k_axial = sec.EA / L0;
  k.k_twist = sec.GJ / L0;
  auto block = [&](double EI, double &diag, double &off) {
    if (theory == BeamTheory::euler) {    // (B5)
      diag = kBendingDiagEuler * EI / L0;
      off = kBendingOffEuler * EI / L0;
    } else {    // (B6)
      const double Phi = kTimoshenkoPhiCoeff * EI / (sec.kappaGA * L0 * L0);
      const double c = EI / (L0 * (1.0 + Phi));
      diag = c * (kBendingDiagEuler + Phi);
      off = c * (kBendingOffEuler - Phi);
    }
  };
  block(sec.EI_h, k.kh_diag, k.kh_off);
  block(sec.EI_w, k.kw_diag, k.kw_off);
  return k;
}

// R(q), body to space, as a value: callers that meet one atom in several bonds
// build it once per atom and pass it to the Rotation overloads below.
struct Rotation {
  double m[3][3];
};

namespace detail {
  inline double dot3(const double a[3], const double b[3])
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  inline void cross3(const double a[3], const double b[3], double c[3])
  {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
  }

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

  // Current chord and end vectors (B2) and the deformation measures (B3).
  struct BeamKinematics {
    double L, inv_L, e[3];
    double a12[3], a13[3], a22[3], a23[3];
    double s, phi, th[2], tw[2];
  };

  MEMBRANE_BEAM_INLINE void beam_kinematics(const double dx[3], const Rotation &R1,
                                            const Rotation &R2, const BeamReference &ref,
                                            BeamKinematics &k)
  {
    mat_vec(R1.m, ref.b1[0], k.a12);
    mat_vec(R1.m, ref.b1[1], k.a13);
    mat_vec(R2.m, ref.b2[0], k.a22);
    mat_vec(R2.m, ref.b2[1], k.a23);
    k.L = std::sqrt(dot3(dx, dx));
    k.inv_L = 1.0 / k.L;
    k.e[0] = dx[0] * k.inv_L;
    k.e[1] = dx[1] * k.inv_L;
    k.e[2] = dx[2] * k.inv_L;
    k.s = k.L - ref.L0;
    k.th[0] = dot3(k.e, k.a13);
    k.th[1] = dot3(k.e, k.a23);
    k.tw[0] = -dot3(k.e, k.a12);
    k.tw[1] = -dot3(k.e, k.a22);
    k.phi = 0.5 * (dot3(k.a22, k.a13) - dot3(k.a23, k.a12));
  }
}    // namespace detail

// R(q) of an end (B2); q must be non-zero.
MEMBRANE_BEAM_INLINE Rotation beam_rotation(const double q[4])
{
  Rotation R;
  detail::quat_to_mat(q, R.m);
  return R;
}

// (B1). Returns false if degenerate: zero (or non-finite) length, or a zero or
// non-finite quaternion. If zm has no part perpendicular to e1 (z_1 = -z_2, or
// both along the bond), e3 falls back to the Cartesian axis least aligned with e1
// (lowest index on ties) made perpendicular to e1: deterministic, and any e3
// perpendicular to e1 gives a stress-free reference.
inline bool beam_reference(const double dx[3], const double q1[4], const double q2[4],
                           BeamReference &ref)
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
  if (!(n > kFrameDegenerateTol)) {    // fallback: least aligned Cartesian axis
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
  return true;
}

// Energy only (B4); same inputs as beam_compute. Requires |dx| > 0.
MEMBRANE_BEAM_INLINE double beam_energy(const double dx[3], const Rotation &R1, const Rotation &R2,
                                        const BeamReference &ref, const BeamStiffness &k)
{
  detail::BeamKinematics kin;
  detail::beam_kinematics(dx, R1, R2, ref, kin);
  const double th0 = kin.th[0], th1 = kin.th[1], tw0 = kin.tw[0], tw1 = kin.tw[1];
  return 0.5 *
      (k.k_axial * kin.s * kin.s + k.k_twist * kin.phi * kin.phi +
       k.kh_diag * (th0 * th0 + th1 * th1) + 2.0 * k.kh_off * th0 * th1 +
       k.kw_diag * (tw0 * tw0 + tw1 * tw1) + 2.0 * k.kw_off * tw0 * tw1);
}

MEMBRANE_BEAM_INLINE double beam_energy(const double dx[3], const double q1[4], const double q2[4],
                                        const BeamReference &ref, const BeamStiffness &k)
{
  return beam_energy(dx, beam_rotation(q1), beam_rotation(q2), ref, k);
}

// Energy, forces and torques: exact derivatives of (B4) via (B7), (B8).
// Requires |dx| > 0 (the result is NaN otherwise; the caller checks). R1, R2 are
// beam_rotation() of the ends' quaternions; the overload after this one takes those.
MEMBRANE_BEAM_INLINE void beam_compute(const double dx[3], const Rotation &R1, const Rotation &R2,
                                       const BeamReference &ref, const BeamStiffness &k,
                                       BeamResult &r)
{
  using namespace detail;
  BeamKinematics kin;
  beam_kinematics(dx, R1, R2, ref, kin);
  const double *e = kin.e;

  // Generalised forces dU/d(measure).
  const double N = k.k_axial * kin.s;
  const double Mt = k.k_twist * kin.phi;
  const double Mh1 = k.kh_diag * kin.th[0] + k.kh_off * kin.th[1];
  const double Mh2 = k.kh_off * kin.th[0] + k.kh_diag * kin.th[1];
  const double Mw1 = k.kw_diag * kin.tw[0] + k.kw_off * kin.tw[1];
  const double Mw2 = k.kw_off * kin.tw[0] + k.kw_diag * kin.tw[1];

  r.energy = 0.5 *
      (N * kin.s + Mt * kin.phi + Mh1 * kin.th[0] + Mh2 * kin.th[1] + Mw1 * kin.tw[0] +
       Mw2 * kin.tw[1]);
  r.stretch = kin.s;
  r.twist = kin.phi;
  r.theta_h[0] = kin.th[0];
  r.theta_h[1] = kin.th[1];
  r.theta_w[0] = kin.tw[0];
  r.theta_w[1] = kin.tw[1];

  // Bending terms are M (e.g_a) with g_1 = Mh1 a13 - Mw1 a12, g_2 = Mh2 a23 - Mw2 a22.
  double g1[3], g2[3], g[3];
  for (int i = 0; i < 3; ++i) {
    g1[i] = Mh1 * kin.a13[i] - Mw1 * kin.a12[i];
    g2[i] = Mh2 * kin.a23[i] - Mw2 * kin.a22[i];
    g[i] = g1[i] + g2[i];
  }

  // dU/dx2 = N e + (g - (e.g) e)/L (B7); f2 = -dU/dx2, f1 = -f2.
  const double eg = dot3(e, g);
  for (int i = 0; i < 3; ++i) {
    const double dUdx2 = N * e[i] + (g[i] - eg * e[i]) * kin.inv_L;
    r.f2[i] = -dUdx2;
    r.f1[i] = dUdx2;
  }

  // (B8): dU/deps1 = Mt tau + g1 x e, dU/deps2 = -Mt tau + g2 x e,
  // tau = dphi/deps1 = (a13 x a22 - a12 x a23)/2 = -dphi/deps2.
  double c1[3], c2[3], g1e[3], g2e[3];
  cross3(kin.a13, kin.a22, c1);
  cross3(kin.a12, kin.a23, c2);
  cross3(g1, e, g1e);
  cross3(g2, e, g2e);
  for (int i = 0; i < 3; ++i) {
    const double Mtau = 0.5 * Mt * (c1[i] - c2[i]);
    r.t1[i] = -Mtau - g1e[i];
    r.t2[i] = Mtau - g2e[i];
  }
}

MEMBRANE_BEAM_INLINE void beam_compute(const double dx[3], const double q1[4], const double q2[4],
                                       const BeamReference &ref, const BeamStiffness &k,
                                       BeamResult &r)
{
  beam_compute(dx, beam_rotation(q1), beam_rotation(q2), ref, k, r);
}

}    // namespace membrane

#endif
