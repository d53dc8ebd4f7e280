// SPDX-License-Identifier: GPL-2.0-only
// Unit tests of the corotational beam kernel (membrane_beam_kernel.h).
// Everything is compared with hand formulas, closed forms of beam theory or
// finite differences of the kernel's own energy; no output of the code is hard-coded.

#include "membrane_beam_kernel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

using membrane::BeamReference;
using membrane::BeamResult;
using membrane::BeamSection;
using membrane::BeamStiffness;
using membrane::BeamTheory;

namespace {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;    // (w, x, y, z)

constexpr double kPi = 3.14159265358979323846;
constexpr BeamTheory kTheories[] = {BeamTheory::euler, BeamTheory::timoshenko};

// Material and section of the tests: w != h so that the two bending planes differ.
constexpr double kE = 5.0e3;
constexpr double kNu = 1.0 / 3.0;
constexpr double kW = 1.0;
constexpr double kH = 0.5;

// ---- small vector / quaternion toolkit, independent of the kernel ----

Vec3 add(const Vec3 &a, const Vec3 &b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 sub(const Vec3 &a, const Vec3 &b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 scale(double s, const Vec3 &a)
{
  return {s * a[0], s * a[1], s * a[2]};
}
double dot(const Vec3 &a, const Vec3 &b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const Vec3 &a)
{
  return std::sqrt(dot(a, a));
}
Vec3 cross(const Vec3 &a, const Vec3 &b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3 &a)
{
  return scale(1.0 / norm(a), a);
}

Quat qmul(const Quat &a, const Quat &b)
{
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
Quat qconj(const Quat &a)
{
  return {a[0], -a[1], -a[2], -a[3]};
}
// exp(rv/2): rotation by |rv| about rv/|rv|.
Quat qexp(const Vec3 &rv)
{
  const double t = norm(rv);
  if (t == 0.0) return {1.0, 0.0, 0.0, 0.0};
  const double s = std::sin(0.5 * t) / t;
  return {std::cos(0.5 * t), s * rv[0], s * rv[1], s * rv[2]};
}
Quat qaxis(const Vec3 &axis, double angle)
{
  return qexp(scale(angle, unit(axis)));
}
// Rotation vector of q (inverse of qexp), angle in [0, pi].
Vec3 qlog(Quat q)
{
  if (q[0] < 0.0) q = {-q[0], -q[1], -q[2], -q[3]};
  const Vec3 v = {q[1], q[2], q[3]};
  const double sv = norm(v);
  if (sv == 0.0) return {0.0, 0.0, 0.0};
  return scale(2.0 * std::atan2(sv, q[0]) / sv, v);
}
// v' = q v q^*
Vec3 rotate(const Quat &q, const Vec3 &v)
{
  const Quat p = qmul(qmul(q, {0.0, v[0], v[1], v[2]}), qconj(q));
  return {p[1], p[2], p[3]};
}

// Relative error of a stacked set of vectors: ||got - want|| / ||want||.
double rel_err(const std::vector<Vec3> &got, const std::vector<Vec3> &want)
{
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < got.size(); ++i) {
    num += dot(sub(got[i], want[i]), sub(got[i], want[i]));
    den += dot(want[i], want[i]);
  }
  return std::sqrt(num / den);
}

struct Rng {
  std::mt19937_64 gen;
  explicit Rng(unsigned long seed) : gen(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  Vec3 direction()
  {
    std::normal_distribution<double> n(0.0, 1.0);
    return unit({n(gen), n(gen), n(gen)});
  }
  Vec3 in_ball(double r) { return scale(r * std::cbrt(uniform(0.0, 1.0)), direction()); }
  Quat rotation(double max_angle) { return qaxis(direction(), uniform(0.0, max_angle)); }
  Quat any_rotation()
  {
    std::normal_distribution<double> n(0.0, 1.0);
    Quat q = {n(gen), n(gen), n(gen), n(gen)};
    const double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double &c : q) c /= s;
    return q;
  }
};

// One bond: its state (dx = x2 - x1, q1, q2) plus reference and stiffness.
struct Bond {
  Vec3 dx;
  Quat q1, q2;
  BeamReference ref;
  BeamStiffness k;
};

// A bond at its reference state: rest length L0 along a random direction, random end
// rotations, stiffness of the test section (a reference that beam_reference rejects fails
// the test).
Bond random_reference_bond(Rng &rng, double L0, BeamTheory theory)
{
  Bond b;
  b.dx = scale(L0, rng.direction());
  b.q1 = rng.any_rotation();
  b.q2 = rng.any_rotation();
  EXPECT_TRUE(membrane::beam_reference(b.dx.data(), b.q1.data(), b.q2.data(), b.ref));
  b.k = membrane::beam_stiffness(membrane::beam_section(kE, kNu, kW, kH), L0, theory);
  return b;
}

BeamResult compute(const Bond &b)
{
  BeamResult r;
  membrane::beam_compute(b.dx.data(), b.q1.data(), b.q2.data(), b.ref, b.k, r);
  return r;
}
double energy(const Bond &b)
{
  return membrane::beam_energy(b.dx.data(), b.q1.data(), b.q2.data(), b.ref, b.k);
}
Vec3 v3(const double a[3])
{
  return {a[0], a[1], a[2]};
}

// A random bond: random reference (direction, length, body frames), then random
// deformation (chord up to 20 % of L0, end rotations up to max_rot) and finally
// an overall random rigid rotation.
Bond random_bond(Rng &rng, BeamTheory theory, double max_rot)
{
  Bond b;
  const double L0 = rng.uniform(0.5, 2.0);
  const Vec3 dx0 = scale(L0, rng.direction());
  const Quat q10 = rng.any_rotation(), q20 = rng.any_rotation();
  EXPECT_TRUE(membrane::beam_reference(dx0.data(), q10.data(), q20.data(), b.ref));
  b.k = membrane::beam_stiffness(membrane::beam_section(kE, kNu, kW, kH), L0, theory);
  const Quat Q = rng.any_rotation();
  b.dx = rotate(Q, add(dx0, rng.in_ball(0.2 * L0)));
  b.q1 = qmul(Q, qmul(rng.rotation(max_rot), q10));
  b.q2 = qmul(Q, qmul(rng.rotation(max_rot), q20));
  return b;
}

// A bond of length L0 along x at rest, identity quaternions, reference taken there.
Bond rest_bond_along_x(double L0, BeamTheory theory, double Lmax = 0.0)
{
  const Quat id = {1.0, 0.0, 0.0, 0.0};
  Bond b{{L0, 0.0, 0.0}, id, id, {}, {}};
  b.k = membrane::beam_stiffness(membrane::beam_section(kE, kNu, kW, kH), L0, theory, Lmax);
  EXPECT_TRUE(membrane::beam_reference(b.dx.data(), id.data(), id.data(), b.ref));
  return b;
}

// ---------------------------------------------------------------- 1. section

TEST(BeamKernel, SectionMatchesHandFormulas)
{
  const double E = 7.0e3, nu = 0.3;
  for (const auto &wh : {std::array<double, 2>{1.0, 0.5}, std::array<double, 2>{0.5, 1.0}}) {
    const double w = wh[0], h = wh[1];
    const BeamSection s = membrane::beam_section(E, nu, w, h);
    const double G = E / 2.6;    // E / (2 (1 + 0.3))
    const double A = 0.5;        // 1 x 0.5 either way
    const double I_h = w * h * h * h / 12.0, I_w = h * w * w * w / 12.0;
    // Roark with a = 1, b = 0.5 in both orientations: b/a = 1/2, b^4/(12 a^4) = 1/192.
    const double J = 1.0 * 0.125 * (1.0 / 3.0 - 0.21 * 0.5 * (1.0 - 1.0 / 192.0));
    EXPECT_NEAR(s.EA, E * A, 1e-12 * E);
    EXPECT_NEAR(s.EI_h, E * I_h, 1e-12 * E);
    EXPECT_NEAR(s.EI_w, E * I_w, 1e-12 * E);
    EXPECT_NEAR(s.GJ, G * J, 1e-12 * E);
    EXPECT_NEAR(s.kappaGA, 5.0 / 6.0 * G * A, 1e-12 * E);
  }
  // w = 1, h = 0.5: out-of-plane (thickness) bending is the soft one.
  const BeamSection s = membrane::beam_section(E, nu, 1.0, 0.5);
  EXPECT_NEAR(s.EI_h, E / 96.0, 1e-12 * E);
  EXPECT_NEAR(s.EI_w, E / 24.0, 1e-12 * E);

  // Roark's J against Saint-Venant's exact series for a 2:1 rectangle:
  // J = a b^3/3 [1 - (192/pi^5)(b/a) sum_{n odd} tanh(n pi a/(2b))/n^5].
  double sum = 0.0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * kPi * 1.0 / (2.0 * 0.5)) / std::pow(n, 5);
  const double J_exact = 0.125 / 3.0 * (1.0 - 192.0 / std::pow(kPi, 5) * 0.5 * sum);
  EXPECT_NEAR(s.GJ / (E / 2.6), J_exact, 2e-3 * J_exact);
}

TEST(BeamKernel, StiffnessMatchesHandFormulas)
{
  const BeamSection s = membrane::beam_section(kE, kNu, kW, kH);
  const double L0 = 0.7;
  const BeamStiffness ke = membrane::beam_stiffness(s, L0, BeamTheory::euler);
  const BeamStiffness kt = membrane::beam_stiffness(s, L0, BeamTheory::timoshenko);
  const double tol = 1e-12 * kE;
  for (const BeamStiffness &k : {ke, kt}) {
    EXPECT_NEAR(k.k_axial, s.EA / L0, tol);
    EXPECT_NEAR(k.k_twist, s.GJ / L0, tol);
  }
  EXPECT_NEAR(ke.kh_diag, 4.0 * s.EI_h / L0, tol);
  EXPECT_NEAR(ke.kh_off, 2.0 * s.EI_h / L0, tol);
  EXPECT_NEAR(ke.kw_diag, 4.0 * s.EI_w / L0, tol);
  EXPECT_NEAR(ke.kw_off, 2.0 * s.EI_w / L0, tol);
  // G = E/(2(1+1/3)) = 3E/8, kappa G A = (5/6)(3E/8)(w h).
  const double kGA = 5.0 / 6.0 * 3.0 * kE / 8.0 * kW * kH;
  for (const double I : {kW * kH * kH * kH / 12.0, kH * kW * kW * kW / 12.0}) {
    const double EI = kE * I;
    const double Phi = 12.0 * EI / (kGA * L0 * L0);
    const double c = EI / (L0 * (1.0 + Phi));
    const bool h_plane = (I < kH * kW * kW * kW / 12.0);
    EXPECT_NEAR(h_plane ? kt.kh_diag : kt.kw_diag, c * (4.0 + Phi), tol);
    EXPECT_NEAR(h_plane ? kt.kh_off : kt.kw_off, c * (2.0 - Phi), tol);
  }
  // Timoshenko tends to Euler when the shear stiffness is huge.
  BeamSection stiff_shear = s;
  stiff_shear.kappaGA *= 1e12;
  const BeamStiffness kl = membrane::beam_stiffness(stiff_shear, L0, BeamTheory::timoshenko);
  EXPECT_NEAR(kl.kh_diag, ke.kh_diag, 1e-9 * ke.kh_diag);
  EXPECT_NEAR(kl.kh_off, ke.kh_off, 1e-9 * ke.kh_diag);
  EXPECT_NEAR(kl.kw_diag, ke.kw_diag, 1e-9 * ke.kw_diag);
  EXPECT_NEAR(kl.kw_off, ke.kw_off, 1e-9 * ke.kw_diag);
}

// ------------------------------------------------------ reference frame, measures

TEST(BeamKernel, ReferenceFrameOfFlatSheetAndMeanZ)
{
  const Quat id = {1.0, 0.0, 0.0, 0.0};
  BeamReference ref;
  // Flat sheet in the xy plane, identity quaternions: e3 = z, e2 = z x e1.
  const Vec3 dx = {0.6, 0.8, 0.0};
  ASSERT_TRUE(membrane::beam_reference(dx.data(), id.data(), id.data(), ref));
  EXPECT_NEAR(ref.L0, 1.0, 1e-15);
  const Vec3 e2 = {-0.8, 0.6, 0.0}, e3 = {0.0, 0.0, 1.0};
  for (const auto *b : {ref.b1, ref.b2}) {
    EXPECT_LT(norm(sub(v3(b[0]), e2)), 1e-15);
    EXPECT_LT(norm(sub(v3(b[1]), e3)), 1e-15);
  }
  // Body z-axes tilted by +-0.4 rad about the bond: e3 is their mean, z; the
  // body-frame vectors map back to e2, e3, and the reference is stress-free.
  const Quat q1 = qaxis(dx, 0.4), q2 = qaxis(dx, -0.4);
  ASSERT_TRUE(membrane::beam_reference(dx.data(), q1.data(), q2.data(), ref));
  for (const auto &qb : {std::make_pair(q1, ref.b1), std::make_pair(q2, ref.b2)}) {
    EXPECT_LT(norm(sub(rotate(qb.first, v3(qb.second[0])), e2)), 1e-15);
    EXPECT_LT(norm(sub(rotate(qb.first, v3(qb.second[1])), e3)), 1e-15);
  }
  Bond b{dx, q1, q2, ref,
         membrane::beam_stiffness(membrane::beam_section(kE, kNu, kW, kH), 1.0, BeamTheory::euler)};
  const BeamResult r = compute(b);
  EXPECT_LT(std::fabs(r.energy), 1e-25);
  EXPECT_LT(norm(v3(r.f2)) + norm(v3(r.t1)) + norm(v3(r.t2)), 1e-11);
}

TEST(BeamKernel, FallbackFrameWhenMeanZIsDegenerate)
{
  const BeamStiffness k = membrane::beam_stiffness(membrane::beam_section(kE, kNu, kW, kH), 1.0,
                                                   BeamTheory::timoshenko);
  const Quat id = {1.0, 0.0, 0.0, 0.0};
  // (a) bond along z with identity quaternions; (b) opposite body z-axes.
  const std::vector<std::array<Quat, 2>> quats = {{id, id}, {id, qaxis({1.0, 0.0, 0.0}, kPi)}};
  const std::vector<Vec3> dxs = {{0.0, 0.0, 1.3}, {1.3, 0.0, 0.0}};
  for (size_t c = 0; c < dxs.size(); ++c) {
    Bond b{dxs[c], quats[c][0], quats[c][1], {}, k};
    ASSERT_TRUE(membrane::beam_reference(b.dx.data(), b.q1.data(), b.q2.data(), b.ref));
    const Vec3 e1 = unit(b.dx);
    const Vec3 e2 = rotate(b.q1, v3(b.ref.b1[0])), e3 = rotate(b.q1, v3(b.ref.b1[1]));
    EXPECT_NEAR(dot(e2, e2), 1.0, 1e-14);
    EXPECT_NEAR(dot(e3, e3), 1.0, 1e-14);
    EXPECT_NEAR(dot(e2, e3), 0.0, 1e-14);
    EXPECT_NEAR(dot(e1, e3), 0.0, 1e-14);
    EXPECT_LT(norm(sub(cross(e3, e1), e2)), 1e-14);
    // Both ends see the same frame, so the reference is stress-free.
    EXPECT_LT(norm(sub(rotate(b.q2, v3(b.ref.b2[0])), e2)), 1e-14);
    EXPECT_LT(norm(sub(rotate(b.q2, v3(b.ref.b2[1])), e3)), 1e-14);
    const BeamResult r = compute(b);
    EXPECT_LT(std::fabs(r.energy), 1e-25);
    EXPECT_LT(norm(v3(r.f2)) + norm(v3(r.t1)) + norm(v3(r.t2)), 1e-11);
  }
}

// Pure modes from a reference with a random but common body frame Q0
// (bond along Q0 x, e2 = Q0 y, e3 = Q0 z): each measure is the imposed rotation
// angle relative to the chord (B3, B4), exactly, up to 170 degrees; the others
// vanish, and U is the quadratic form of (B5).
TEST(BeamKernel, MeasuresOfPureModesAreExactAngles)
{
  Rng rng(7);
  const double L0 = 1.3;
  for (BeamTheory theory : kTheories) {
    for (const double alpha : {0.37, 1.2, kPi / 2, 2.2, 170.0 * kPi / 180.0}) {
      const Quat Q0 = rng.any_rotation();
      const Vec3 e1 = rotate(Q0, {1, 0, 0}), e2 = rotate(Q0, {0, 1, 0}), e3 = rotate(Q0, {0, 0, 1});
      Bond ref_bond{scale(L0, e1), Q0, Q0, {}, {}};
      ref_bond.k = membrane::beam_stiffness(membrane::beam_section(kE, kNu, kW, kH), L0, theory);
      ASSERT_TRUE(membrane::beam_reference(ref_bond.dx.data(), Q0.data(), Q0.data(), ref_bond.ref));
      const BeamStiffness &k = ref_bond.k;

      struct Mode {
        Vec3 dx;
        Quat q1, q2;
        double s, phi, th0, th1, tw0, tw1;
      };
      const double a = alpha;
      // chord tilted by the angle alpha/2 (kept below 90 degrees), ends fixed
      const double tilt = 0.5 * alpha, d = L0 * std::tan(tilt), Ld = std::hypot(L0, d);
      const std::vector<Mode> modes = {
          {scale(L0 + 0.05, e1), Q0, Q0, 0.05, 0, 0, 0, 0, 0},                // stretch
          {scale(L0, e1), Q0, qmul(qaxis(e1, a), Q0), 0, a, 0, 0, 0, 0},      // twist
          {scale(L0, e1), qmul(qaxis(e1, -a), Q0), Q0, 0, a, 0, 0, 0, 0},     // twist, end 1
          {scale(L0, e1), qmul(qaxis(e2, a), Q0), Q0, 0, 0, a, 0, 0, 0},      // about e2, end 1
          {scale(L0, e1), Q0, qmul(qaxis(e2, -a), Q0), 0, 0, 0, -a, 0, 0},    // about e2, end 2
          {scale(L0, e1), qmul(qaxis(e3, -a), Q0), Q0, 0, 0, 0, 0, -a, 0},    // about e3, end 1
          {scale(L0, e1), Q0, qmul(qaxis(e3, a), Q0), 0, 0, 0, 0, 0, a},      // about e3, end 2
          {add(scale(L0, e1), scale(d, e3)), Q0, Q0, Ld - L0, 0, tilt, tilt, 0, 0},    // tilt
          {add(scale(L0, e1), scale(d, e2)), Q0, Q0, Ld - L0, 0, 0, 0, -tilt, -tilt},
      };
      for (const Mode &m : modes) {
        Bond b = ref_bond;
        b.dx = m.dx;
        b.q1 = m.q1;
        b.q2 = m.q2;
        const BeamResult r = compute(b);
        EXPECT_NEAR(r.stretch, m.s, 1e-14);
        EXPECT_NEAR(r.twist, m.phi, 1e-13) << "alpha " << alpha;
        EXPECT_NEAR(r.theta_h[0], m.th0, 1e-13) << "alpha " << alpha;
        EXPECT_NEAR(r.theta_h[1], m.th1, 1e-13) << "alpha " << alpha;
        EXPECT_NEAR(r.theta_w[0], m.tw0, 1e-13) << "alpha " << alpha;
        EXPECT_NEAR(r.theta_w[1], m.tw1, 1e-13) << "alpha " << alpha;
        const double U = 0.5 * k.k_axial * m.s * m.s + 0.5 * k.k_twist * m.phi * m.phi +
            0.5 * (k.kh_diag * (m.th0 * m.th0 + m.th1 * m.th1) + 2 * k.kh_off * m.th0 * m.th1) +
            0.5 * (k.kw_diag * (m.tw0 * m.tw0 + m.tw1 * m.tw1) + 2 * k.kw_off * m.tw0 * m.tw1);
        EXPECT_NEAR(r.energy, U, 1e-12 * U);
        EXPECT_NEAR(energy(b), U, 1e-12 * U);
      }
    }
  }
}

// At large twist the bending angles are measured in the common element frame (B3):
// both ends bent by the same angle in the same physical plane, with a twist of 120
// degrees between them, give equal theta_h at both ends (and no theta_w).
TEST(BeamKernel, BendingPlanesStayRightAtLargeTwist)
{
  const double L0 = 1.0, beta = 0.4, twist = 2.0 * kPi / 3.0;
  Bond b = rest_bond_along_x(L0, BeamTheory::euler);
  // Twist the two ends by -+twist/2 about the chord, then bend both about y by beta.
  const Quat bend = qaxis({0, 1, 0}, beta);
  b.q1 = qmul(bend, qaxis({1, 0, 0}, -0.5 * twist));
  b.q2 = qmul(bend, qaxis({1, 0, 0}, 0.5 * twist));
  const BeamResult r = compute(b);
  EXPECT_NEAR(r.theta_h[0], beta, 1e-12);
  EXPECT_NEAR(r.theta_h[1], beta, 1e-12);
  EXPECT_NEAR(r.theta_w[0], 0.0, 1e-12);
  EXPECT_NEAR(r.theta_w[1], 0.0, 1e-12);
  // The twist stays exact although both ends are bent (each end's frame is carried
  // onto the chord by its smallest rotation): e1 and the bent axis are in the xz plane.
  EXPECT_NEAR(r.twist, twist, 1e-12);
}

// Near rest the measures are the components of the end's rotation vector to first
// order (as the sines of earlier versions were), so the stiffness at rest, and every
// small-load closed form below, is unchanged.
TEST(BeamKernel, SmallRotationsMeasureTheRotationVector)
{
  const double L0 = 1.0;
  Bond b = rest_bond_along_x(L0, BeamTheory::euler);
  for (const double a : {1e-6, 1e-4, 1e-3, 2e-2}) {
    b.q1 = qaxis({0.3, 1.0, -0.6}, a);    // rotation with components on all three axes
    const BeamResult r = compute(b);
    const Vec3 rv = qlog(b.q1);
    EXPECT_NEAR(r.twist, -rv[0], a * a);
    EXPECT_NEAR(r.theta_h[0], rv[1], a * a);
    EXPECT_NEAR(r.theta_w[0], rv[2], a * a);
  }
}

// ---------------------------------------------------------- 2. exact gradient

TEST(BeamKernel, ForcesAndTorquesAreExactGradient)
{
  constexpr double kStep = 1e-6;
  constexpr double kTol = 1e-6;
  constexpr int kTrials = 100;
  Rng rng(12345);
  for (BeamTheory theory : kTheories) {
    for (int trial = 0; trial < kTrials; ++trial) {
      const Bond b = random_bond(rng, theory, trial < kTrials / 2 ? 0.5 : 2.5);
      const BeamResult r = compute(b);
      EXPECT_NEAR(r.energy, energy(b), 1e-13 * r.energy);

      std::vector<Vec3> f_fd(2), t_fd(2);
      for (int c = 0; c < 3; ++c) {
        Vec3 h = {0.0, 0.0, 0.0};
        h[c] = kStep;
        Bond p = b, m = b;
        // x2 -> x2 +- h moves dx by +-h; x1 -> x1 +- h moves it by -+h.
        p.dx = add(b.dx, h);
        m.dx = sub(b.dx, h);
        const double dU = (energy(p) - energy(m)) / (2 * kStep);
        f_fd[1][c] = -dU;
        f_fd[0][c] = dU;
        p = b, m = b;
        p.q1 = qmul(qexp(h), b.q1);
        m.q1 = qmul(qexp(scale(-1.0, h)), b.q1);
        t_fd[0][c] = -(energy(p) - energy(m)) / (2 * kStep);
        p = b, m = b;
        p.q2 = qmul(qexp(h), b.q2);
        m.q2 = qmul(qexp(scale(-1.0, h)), b.q2);
        t_fd[1][c] = -(energy(p) - energy(m)) / (2 * kStep);
      }
      const double ef = rel_err({v3(r.f1), v3(r.f2)}, f_fd);
      const double et = rel_err({v3(r.t1), v3(r.t2)}, t_fd);
      EXPECT_LT(ef, kTol) << "trial " << trial;
      EXPECT_LT(et, kTol) << "trial " << trial;
    }
  }
}

// ------------------------------------------------------------- 3. objectivity

TEST(BeamKernel, ObjectiveUnderLargeRigidRotations)
{
  constexpr double kTol = 1e-10;
  Rng rng(99);
  const std::vector<Vec3> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {-0.3, 0.8, 0.2}};
  const std::vector<double> angles_deg = {1.0, 45.0, 90.0, 135.0, 179.0};
  for (BeamTheory theory : kTheories) {
    for (int trial = 0; trial < 10; ++trial) {
      const Bond b = random_bond(rng, theory, 1.5);
      const BeamResult r = compute(b);
      ASSERT_GT(r.energy, 0.0);
      for (const Vec3 &axis : axes) {
        for (double deg : angles_deg) {
          const Quat Q = qaxis(axis, deg * kPi / 180.0);
          Bond br = b;
          br.dx = rotate(Q, b.dx);
          br.q1 = qmul(Q, b.q1);
          br.q2 = qmul(Q, b.q2);
          const BeamResult rr = compute(br);
          EXPECT_NEAR(rr.energy, r.energy, kTol * r.energy);
          EXPECT_NEAR(energy(br), r.energy, kTol * r.energy);
          const std::vector<Vec3> want = {rotate(Q, v3(r.f1)), rotate(Q, v3(r.f2)),
                                          rotate(Q, v3(r.t1)), rotate(Q, v3(r.t2))};
          const std::vector<Vec3> got = {v3(rr.f1), v3(rr.f2), v3(rr.t1), v3(rr.t2)};
          EXPECT_LT(rel_err({got[0], got[1]}, {want[0], want[1]}), kTol);
          EXPECT_LT(rel_err({got[2], got[3]}, {want[2], want[3]}), kTol);
        }
      }
    }
  }
}

TEST(BeamKernel, StrainIsTheStretchOverTheRestLength)
{
  // (S1): the strain the style watches for self-avoidance, computed in the kernel's lanes
  Rng rng(77);
  for (int trial = 0; trial < 20; ++trial) {
    const double L0 = rng.uniform(0.5, 2.0);
    Bond b = random_reference_bond(rng, L0, BeamTheory::euler);
    const double L = L0 * rng.uniform(0.5, 3.0);
    b.dx = scale(L / L0, b.dx);
    const BeamResult r = compute(b);
    EXPECT_NEAR(r.strain, (L - L0) / L0, 1e-14 * L / L0);
    EXPECT_EQ(r.strain, r.stretch / b.ref.L0);
  }
}

TEST(BeamKernel, UndeformedIsStressFree)
{
  Rng rng(2024);
  for (BeamTheory theory : kTheories) {
    for (int trial = 0; trial < 20; ++trial) {
      const double L0 = rng.uniform(0.5, 2.0);
      const Bond b = random_reference_bond(rng, L0, theory);
      // Scales: force ~ k_axial L0 + k_bend/L0, torque ~ force L0, energy ~ force L0.
      const double F = b.k.k_axial * L0 + (b.k.kh_diag + b.k.kw_diag + b.k.k_twist) / L0;
      const double eps = std::numeric_limits<double>::epsilon();
      for (int rot = 0; rot < 2; ++rot) {
        Bond s = b;
        if (rot == 1) {    // the same reference state, rigidly rotated
          const Quat Q = qaxis(rng.direction(), rng.uniform(0.5, kPi));
          s.dx = rotate(Q, b.dx);
          s.q1 = qmul(Q, b.q1);
          s.q2 = qmul(Q, b.q2);
        }
        const BeamResult r = compute(s);
        EXPECT_LT(std::fabs(r.energy), 1e3 * eps * eps * F * L0);
        for (const Vec3 &f : {v3(r.f1), v3(r.f2)}) EXPECT_LT(norm(f), 1e2 * eps * F);
        for (const Vec3 &t : {v3(r.t1), v3(r.t2)}) EXPECT_LT(norm(t), 1e2 * eps * F * L0);
      }
    }
  }
}

// ------------------------------------------------------------------ 4. balance

TEST(BeamKernel, ForceAndMomentBalance)
{
  Rng rng(31415);
  const double eps = std::numeric_limits<double>::epsilon();
  for (BeamTheory theory : kTheories) {
    for (int trial = 0; trial < 200; ++trial) {
      const Bond b = random_bond(rng, theory, 2.5);
      const BeamResult r = compute(b);
      const Vec3 f1 = v3(r.f1), f2 = v3(r.f2), t1 = v3(r.t1), t2 = v3(r.t2);
      ASSERT_GT(norm(f2), 0.0);
      EXPECT_LT(norm(add(f1, f2)), 10 * eps * norm(f2));
      // Angular momentum about end 1: r1 x f1 + r2 x f2 + t1 + t2 with r2 - r1 = dx.
      const double scale_m = norm(t1) + norm(t2) + norm(b.dx) * norm(f2);
      EXPECT_LT(norm(add(add(t1, t2), cross(b.dx, f2))), 100 * eps * scale_m);
    }
  }
}

// -------------------------------------------------------------- 5. cantilever

// A straight chain of n elements along x, identity quaternions, node 0 clamped.
// Static equilibrium under a tip force F and moment M by Newton iteration with a
// central-difference Jacobian of the kernel's forces and torques.
struct Cantilever {
  int n;
  double length;
  std::vector<Vec3> x;
  std::vector<Quat> q;
  std::vector<BeamReference> ref;
  BeamStiffness k;

  Cantilever(int n_el, double len, BeamTheory theory) : n(n_el), length(len)
  {
    const double L0 = len / n;
    for (int i = 0; i <= n; ++i) {
      x.push_back({i * L0, 0.0, 0.0});
      q.push_back({1.0, 0.0, 0.0, 0.0});
    }
    ref.resize(n);
    for (int i = 0; i < n; ++i) {
      const Vec3 dx = sub(x[i + 1], x[i]);
      EXPECT_TRUE(membrane::beam_reference(dx.data(), q[i].data(), q[i + 1].data(), ref[i]));
    }
    k = membrane::beam_stiffness(membrane::beam_section(kE, kNu, kW, kH), L0, theory);
  }

  // Net force and torque on the free nodes 1..n (6 n numbers).
  std::vector<double> residual(const std::vector<Vec3> &xs, const std::vector<Quat> &qs,
                               const Vec3 &F, const Vec3 &M) const
  {
    std::vector<double> res(6 * n, 0.0);
    for (int i = 0; i < n; ++i) {
      const Vec3 dx = sub(xs[i + 1], xs[i]);
      BeamResult r;
      membrane::beam_compute(dx.data(), qs[i].data(), qs[i + 1].data(), ref[i], k, r);
      for (int c = 0; c < 3; ++c) {
        if (i > 0) {
          res[6 * (i - 1) + c] += r.f1[c];
          res[6 * (i - 1) + 3 + c] += r.t1[c];
        }
        res[6 * i + c] += r.f2[c];
        res[6 * i + 3 + c] += r.t2[c];
      }
    }
    for (int c = 0; c < 3; ++c) {
      res[6 * (n - 1) + c] += F[c];
      res[6 * (n - 1) + 3 + c] += M[c];
    }
    return res;
  }

  // dof j of the free nodes: position or left rotation increment of node j/6 + 1.
  static void perturb(std::vector<Vec3> &xs, std::vector<Quat> &qs, int j, double h)
  {
    const int node = j / 6 + 1, c = j % 6;
    if (c < 3) {
      xs[node][c] += h;
    } else {
      Vec3 rv = {0.0, 0.0, 0.0};
      rv[c - 3] = h;
      qs[node] = qmul(qexp(rv), qs[node]);
    }
  }

  // Solves A d = b in place (Gaussian elimination with partial pivoting).
  static std::vector<double> solve(std::vector<std::vector<double>> A, std::vector<double> b)
  {
    const int m = static_cast<int>(b.size());
    for (int c = 0; c < m; ++c) {
      int p = c;
      for (int r = c + 1; r < m; ++r)
        if (std::fabs(A[r][c]) > std::fabs(A[p][c])) p = r;
      std::swap(A[c], A[p]);
      std::swap(b[c], b[p]);
      for (int r = c + 1; r < m; ++r) {
        const double f = A[r][c] / A[c][c];
        for (int cc = c; cc < m; ++cc) A[r][cc] -= f * A[c][cc];
        b[r] -= f * b[c];
      }
    }
    std::vector<double> d(m);
    for (int r = m - 1; r >= 0; --r) {
      double s = b[r];
      for (int cc = r + 1; cc < m; ++cc) s -= A[r][cc] * d[cc];
      d[r] = s / A[r][r];
    }
    return d;
  }

  // Returns the final residual norm.
  double solve_static(const Vec3 &F, const Vec3 &M)
  {
    constexpr double kJacStep = 1e-6;
    constexpr int kMaxIter = 20;
    const int m = 6 * n;
    double res_norm = 0.0;
    for (int it = 0; it < kMaxIter; ++it) {
      const std::vector<double> res = residual(x, q, F, M);
      res_norm = 0.0;
      for (double v : res) res_norm += v * v;
      res_norm = std::sqrt(res_norm);
      std::vector<std::vector<double>> J(m, std::vector<double>(m));
      for (int j = 0; j < m; ++j) {
        std::vector<Vec3> xp = x, xm = x;
        std::vector<Quat> qp = q, qm = q;
        perturb(xp, qp, j, kJacStep);
        perturb(xm, qm, j, -kJacStep);
        const std::vector<double> rp = residual(xp, qp, F, M), rm = residual(xm, qm, F, M);
        for (int r = 0; r < m; ++r) J[r][j] = (rp[r] - rm[r]) / (2 * kJacStep);
      }
      std::vector<double> rhs(m);
      for (int r = 0; r < m; ++r) rhs[r] = -res[r];
      const std::vector<double> d = solve(J, rhs);
      double dn = 0.0;
      for (int j = 0; j < m; ++j) {
        perturb(x, q, j, d[j]);
        dn = std::max(dn, std::fabs(d[j]));
      }
      if (dn < 1e-15 * length) break;
    }
    const std::vector<double> res = residual(x, q, F, M);
    res_norm = 0.0;
    for (double v : res) res_norm += v * v;
    return std::sqrt(res_norm);
  }
};

enum class Load { force_z, force_y, moment_y, moment_z, axial, torque };

// Closed-form displacement u and rotation vector rot at abscissa s of a cantilever
// of length L clamped at s = 0 (beam along x, e2 = y, e3 = z), tip load of size P.
void closed_form(Load load, BeamTheory theory, double P, double L, double s, Vec3 &u, Vec3 &rot)
{
  const BeamSection sec = membrane::beam_section(kE, kNu, kW, kH);
  const double G = kE / (2.0 * (1.0 + kNu));
  const double A = kW * kH, I_h = kW * kH * kH * kH / 12.0, I_w = kH * kW * kW * kW / 12.0;
  const double J = sec.GJ / G;    // Roark's J, checked against hand formulas above
  const double shear = theory == BeamTheory::timoshenko ? P * s / (5.0 / 6.0 * G * A) : 0.0;
  u = {0.0, 0.0, 0.0};
  rot = {0.0, 0.0, 0.0};
  // Tip force: w = P s^2 (3L - s)/(6EI) (+ P s/(kappa G A)), slope P (2Ls - s^2)/(2EI);
  // a positive slope along z is a negative rotation about y.
  const double cubic = P * s * s * (3 * L - s) / 6.0, slope = P * (2 * L * s - s * s) / 2.0;
  switch (load) {
    case Load::force_z:
      u[2] = cubic / (kE * I_h) + shear;
      rot[1] = -slope / (kE * I_h);
      break;
    case Load::force_y:
      u[1] = cubic / (kE * I_w) + shear;
      rot[2] = slope / (kE * I_w);
      break;
    case Load::moment_y:    // rotation M s/(EI), deflection -M s^2/(2EI) along z
      rot[1] = P * s / (kE * I_h);
      u[2] = -P * s * s / (2 * kE * I_h);
      break;
    case Load::moment_z:
      rot[2] = P * s / (kE * I_w);
      u[1] = P * s * s / (2 * kE * I_w);
      break;
    case Load::axial:
      u[0] = P * s / (kE * A);
      break;
    case Load::torque:
      rot[0] = P * s / (G * J);
      break;
  }
}

void check_cantilever(int n_el, BeamTheory theory)
{
  constexpr double kTol = 5e-3;    // 0.5 %
  constexpr double L = 1.0;
  struct Case {
    Load load;
    double P;    // chosen so that displacements/rotations are ~1e-4 (linear regime)
    const char *name;
  };
  const Case cases[] = {
      {Load::force_z, 1e-2, "tip force z"},   {Load::force_y, 4e-2, "tip force y"},
      {Load::moment_y, 1e-2, "tip moment y"}, {Load::moment_z, 4e-2, "tip moment z"},
      {Load::axial, 0.25, "axial"},           {Load::torque, 5e-3, "torque x"}};
  for (const Case &c : cases) {
    Cantilever cant(n_el, L, theory);
    Vec3 F = {0.0, 0.0, 0.0}, M = {0.0, 0.0, 0.0};
    switch (c.load) {
      case Load::force_z:
        F[2] = c.P;
        break;
      case Load::force_y:
        F[1] = c.P;
        break;
      case Load::moment_y:
        M[1] = c.P;
        break;
      case Load::moment_z:
        M[2] = c.P;
        break;
      case Load::axial:
        F[0] = c.P;
        break;
      case Load::torque:
        M[0] = c.P;
        break;
    }
    const double res = cant.solve_static(F, M);
    // Converged far below what the 0.5 % checks need (the round-off floor of the
    // residual is ~1e-12 of the element stiffness times the strain, ~1e-10 P here).
    EXPECT_LT(res, 1e-6 * c.P) << c.name;

    // Scale of the response: the largest closed-form value (rotations times L).
    Vec3 u_tip, r_tip;
    closed_form(c.load, theory, c.P, L, L, u_tip, r_tip);
    double big = 0.0;
    for (int i = 0; i < 3; ++i) big = std::max({big, std::fabs(u_tip[i]), L * std::fabs(r_tip[i])});
    ASSERT_GT(big, 0.0);
    // Every node: nonzero closed-form components within 0.5 %, the rest ~0.
    for (int node = 1; node <= n_el; ++node) {
      const double s = node * L / n_el;
      Vec3 u_want, r_want;
      closed_form(c.load, theory, c.P, L, s, u_want, r_want);
      const Vec3 u = sub(cant.x[node], {s, 0.0, 0.0});
      const Vec3 rv = qlog(cant.q[node]);
      for (int i = 0; i < 3; ++i) {
        const double tol_u = u_want[i] != 0.0 ? kTol * std::fabs(u_want[i]) : kTol * big;
        const double tol_r = r_want[i] != 0.0 ? kTol * std::fabs(r_want[i]) : kTol * big / L;
        EXPECT_NEAR(u[i], u_want[i], tol_u) << c.name << " node " << node << " u" << i;
        EXPECT_NEAR(rv[i], r_want[i], tol_r) << c.name << " node " << node << " rot" << i;
      }
    }
  }
}

TEST(BeamKernel, CantileverOneElementEuler)
{
  check_cantilever(1, BeamTheory::euler);
}
TEST(BeamKernel, CantileverOneElementTimoshenko)
{
  check_cantilever(1, BeamTheory::timoshenko);
}
TEST(BeamKernel, CantileverTenElementsEuler)
{
  check_cantilever(10, BeamTheory::euler);
}
TEST(BeamKernel, CantileverTenElementsTimoshenko)
{
  check_cantilever(10, BeamTheory::timoshenko);
}

// The Timoshenko shear term is not negligible for this thick beam, so the test
// above really distinguishes the theories: check that it is well above tolerance.
TEST(BeamKernel, CantileverShearTermIsSignificant)
{
  Vec3 ue, ut, r;
  closed_form(Load::force_z, BeamTheory::euler, 1e-2, 1.0, 1.0, ue, r);
  closed_form(Load::force_z, BeamTheory::timoshenko, 1e-2, 1.0, 1.0, ut, r);
  EXPECT_GT(ut[2] / ue[2] - 1.0, 0.1);
}

// ------------------------------------------------------------ 6. large rotation

// The classic test of corotational beams: a straight chain of 16 elements clamped at
// one end, loaded by a pure end moment M, rolls into a circular arc; each element
// turns by M L0/(EI) (the exact angles make this hold at any M, not only near 0),
// the nodes lie on a circle of radius L0/(2 sin(alpha/2)) -> EI/M, and at
// M = 2 pi EI/L the chain closes into a full circle: the tip back at the base.
TEST(BeamKernel, PureMomentRollsTheChainIntoACircle)
{
  constexpr int kElements = 16;
  constexpr double L = 1.0, L0 = L / kElements;
  const BeamSection sec = membrane::beam_section(kE, kNu, kW, kH);
  struct Plane {
    int axis;    // moment about y (h plane, EI_h) or z (w plane, EI_w)
    double EI;
  };
  for (BeamTheory theory : kTheories) {
    for (const Plane plane : {Plane{1, sec.EI_h}, Plane{2, sec.EI_w}}) {
      Cantilever chain(kElements, L, theory);
      const double M_full = 2.0 * kPi * plane.EI / L;
      constexpr int kLoadSteps = 32;
      for (int step = 1; step <= kLoadSteps; ++step) {
        const double M = M_full * step / kLoadSteps;
        Vec3 Mv = {0.0, 0.0, 0.0};
        Mv[plane.axis] = M;
        const double res = chain.solve_static({0.0, 0.0, 0.0}, Mv);
        ASSERT_LT(res, 1e-8 * M / L0) << "load step " << step;
        const double alpha = M * L0 / plane.EI;    // turn of each element
        for (int i = 0; i < kElements; ++i) {
          const Vec3 rel = qlog(qmul(chain.q[i + 1], qconj(chain.q[i])));
          EXPECT_NEAR(norm(rel), alpha, 1e-7 * alpha) << "element " << i << " step " << step;
          EXPECT_NEAR(norm(sub(chain.x[i + 1], chain.x[i])), L0, 1e-9 * L0);
        }
        // the nodes lie on the circle through the base tangent to x
        const double R = L0 / (2.0 * std::sin(0.5 * alpha));
        Vec3 centre = {0.0, 0.0, 0.0};
        centre[plane.axis == 1 ? 2 : 1] = plane.axis == 1 ? -R : R;
        for (int i = 0; i <= kElements; ++i)
          EXPECT_NEAR(norm(sub(chain.x[i], centre)), R, 1e-8 * R) << "node " << i;
        EXPECT_LT(std::fabs(R * M / plane.EI - 1.0), 7e-3);    // arc radius EI/M
      }
      // full circle: every element turned 22.5 degrees, the tip is back at the base
      const Vec3 tip = chain.x[kElements];
      EXPECT_LT(norm(tip), 1e-6 * L);
      EXPECT_LT(norm(tip), 1e-2 * L);    // the 1 % of L
      const Vec3 rel = qlog(qmul(chain.q[1], qconj(chain.q[0])));
      EXPECT_NEAR(norm(rel) * 180.0 / kPi, 22.5, 1e-6);
    }
  }
}

// One end rotated by 0..170 degrees about each section axis and about the chord, the
// positions held: the energy rises monotonically, the moment about the rotation axis
// restores at every angle, and equals the linear beam's (4 EI/L0 or GJ/L0 times the
// angle) exactly, not only near rest.
TEST(BeamKernel, EndRotationToOneSeventyDegreesIsMonotoneAndRestoring)
{
  const double L0 = 1.0;
  for (BeamTheory theory : kTheories) {
    Bond b = rest_bond_along_x(L0, theory);
    const double stiff[3] = {b.k.k_twist, b.k.kh_diag, b.k.kw_diag};
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 n = {0.0, 0.0, 0.0};
      n[axis] = 1.0;
      double last = -1.0;
      for (int deg = 1; deg <= 170; ++deg) {
        const double a = deg * kPi / 180.0;
        b.q2 = qaxis(n, a);
        const BeamResult r = compute(b);
        EXPECT_GT(r.energy, last) << "axis " << axis << " at " << deg << " deg";
        last = r.energy;
        const double moment = dot(v3(r.t2), n);
        EXPECT_LT(moment, 0.0) << "axis " << axis << " at " << deg << " deg";
        EXPECT_NEAR(-moment, stiff[axis] * a, 1e-9 * stiff[axis] * a) << "axis " << axis;
        EXPECT_NEAR(r.energy, 0.5 * stiff[axis] * a * a, 1e-9 * stiff[axis] * a * a);
      }
    }
  }
}

// The twist keeps its winding past pi when the caller passes the previous twist (B3):
// one end turned about the chord in 5 degree steps to 340 degrees stores GJ/(2 L0) phi^2
// with phi the whole angle, the moment restores at every step, the gradient is exact
// beyond pi, and bending planes stay right at a twist of 200 degrees.
TEST(BeamKernel, TwistKeepsItsWindingPastPi)
{
  const double L0 = 1.0;
  for (BeamTheory theory : kTheories) {
    Bond b = rest_bond_along_x(L0, theory);
    double prev = 0.0, last_energy = 0.0;
    for (int deg = 5; deg <= 340; deg += 5) {
      const double a = deg * kPi / 180.0;
      b.q2 = qaxis({1, 0, 0}, a);
      BeamResult r;
      membrane::beam_compute(b.dx.data(), b.q1.data(), b.q2.data(), b.ref, b.k, r, prev);
      EXPECT_NEAR(r.twist, a, 1e-12) << deg;
      EXPECT_NEAR(r.energy, 0.5 * b.k.k_twist * a * a, 1e-9 * r.energy) << deg;
      EXPECT_GT(r.energy, last_energy) << deg;
      EXPECT_NEAR(r.t2[0], -b.k.k_twist * a, 1e-9 * b.k.k_twist * a) << deg;
      EXPECT_NEAR(membrane::beam_energy(b.dx.data(), b.q1.data(), b.q2.data(), b.ref, b.k, prev),
                  r.energy, 1e-12 * r.energy);
      last_energy = r.energy;
      prev = r.twist;
    }
    // without the history the principal value comes back: 340 degrees reads as -20
    BeamResult r0;
    membrane::beam_compute(b.dx.data(), b.q1.data(), b.q2.data(), b.ref, b.k, r0);
    EXPECT_NEAR(r0.twist, -20.0 * kPi / 180.0, 1e-12);

    // finite differences of the energy at a twist of 200 degrees, deformed, prev = 195
    Rng rng(5);
    const double prev200 = 195.0 * kPi / 180.0;
    Bond d = b;
    d.q2 = qmul(rng.rotation(0.3), qaxis({1, 0, 0}, 200.0 * kPi / 180.0));
    d.q1 = rng.rotation(0.3);
    d.dx = add(b.dx, rng.in_ball(0.1));
    BeamResult r;
    membrane::beam_compute(d.dx.data(), d.q1.data(), d.q2.data(), d.ref, d.k, r, prev200);
    ASSERT_GT(std::fabs(r.twist), kPi);
    const double h = 1e-6;
    std::vector<Vec3> t_fd(2), t_got = {v3(r.t1), v3(r.t2)};
    for (int c = 0; c < 3; ++c) {
      Vec3 hv = {0.0, 0.0, 0.0};
      hv[c] = h;
      for (int end = 0; end < 2; ++end) {
        Bond p = d, m = d;
        Quat &qp = end ? p.q2 : p.q1, &qm = end ? m.q2 : m.q1;
        qp = qmul(qexp(hv), qp);
        qm = qmul(qexp(scale(-1.0, hv)), qm);
        t_fd[end][c] =
            -(membrane::beam_energy(p.dx.data(), p.q1.data(), p.q2.data(), p.ref, p.k, prev200) -
              membrane::beam_energy(m.dx.data(), m.q1.data(), m.q2.data(), m.ref, m.k, prev200)) /
            (2 * h);
      }
    }
    EXPECT_LT(rel_err(t_got, t_fd), 1e-6);

    // both ends bent by 0.4 about y after a relative twist of 200 degrees: equal theta_h
    const Quat bend = qaxis({0, 1, 0}, 0.4);
    Bond e = b;
    e.q1 = qmul(bend, qaxis({1, 0, 0}, -100.0 * kPi / 180.0));
    e.q2 = qmul(bend, qaxis({1, 0, 0}, 100.0 * kPi / 180.0));
    membrane::beam_compute(e.dx.data(), e.q1.data(), e.q2.data(), e.ref, e.k, r, prev200);
    EXPECT_NEAR(r.twist, 200.0 * kPi / 180.0, 1e-12);
    EXPECT_NEAR(r.theta_h[0], 0.4, 1e-12);
    EXPECT_NEAR(r.theta_h[1], 0.4, 1e-12);
    EXPECT_NEAR(r.theta_w[0], 0.0, 1e-12);
    EXPECT_NEAR(r.theta_w[1], 0.0, 1e-12);
  }
}

// ---------------------------------------------------------------- 7. tether

// (B5): with a tether the axial force is k s/(1 - s^2/R^2)^2 (energy k s^2/(2 (1 - s^2/R^2))):
// within 1 % of the linear law below 2 % strain, diverging at Lmax; linear in compression;
// and the derivative of the tether energy.
TEST(BeamKernel, TetherIsLinearAtSmallStrainAndDivergesAtLmax)
{
  const double L0 = 1.0, Lmax = std::sqrt(3.0);
  const BeamSection sec = membrane::beam_section(kE, kNu, kW, kH);
  Bond b = rest_bond_along_x(L0, BeamTheory::euler, Lmax);
  EXPECT_NEAR(b.k.tether_inv_range_sq, 1.0 / ((Lmax - L0) * (Lmax - L0)),
              1e-15 / ((Lmax - L0) * (Lmax - L0)));
  const double EA_L0 = sec.EA / L0;
  double last_ratio = 1.0;
  for (const double strain : {-0.3, -0.02, 0.001, 0.01, 0.02, 0.2, 0.5, 0.7, 0.73, 0.732}) {
    b.dx = {L0 * (1.0 + strain), 0.0, 0.0};
    const BeamResult r = compute(b);
    const double N = r.f1[0];    // tension pulls end 1 towards +x
    const double ratio = N / (EA_L0 * L0 * strain);
    if (strain <= 0.0) {
      EXPECT_NEAR(ratio, 1.0, 1e-12) << strain;
      continue;
    }
    if (strain <= 0.02) { EXPECT_LT(ratio - 1.0, 1e-2) << strain; }
    const double s = L0 * strain, y2 = s * s / ((Lmax - L0) * (Lmax - L0));
    EXPECT_NEAR(ratio, 1.0 / ((1.0 - y2) * (1.0 - y2)), 1e-10 / ((1.0 - y2) * (1.0 - y2)));
    EXPECT_NEAR(r.energy, 0.5 * EA_L0 * s * s / (1.0 - y2), 1e-12 * r.energy / (1.0 - y2));
    EXPECT_GT(ratio, last_ratio);
    last_ratio = ratio;
    // and N = dU/ds (central difference)
    const double h = 1e-4 * std::min(L0, Lmax - b.dx[0]);
    Bond bp = b, bm = b;
    bp.dx[0] += h;
    bm.dx[0] -= h;
    EXPECT_NEAR((energy(bp) - energy(bm)) / (2 * h), N, 1e-6 * N);
  }
  EXPECT_GT(last_ratio, 100.0);    // 0.2 % below Lmax
  // without a tether the law stays linear
  b.k = membrane::beam_stiffness(sec, L0, BeamTheory::euler);
  EXPECT_EQ(b.k.tether_inv_range_sq, 0.0);
  b.dx = {1.7 * L0, 0.0, 0.0};
  EXPECT_NEAR(compute(b).f1[0], EA_L0 * 0.7 * L0, 1e-12 * EA_L0);
}

// ------------------------------------------------------------ 8. atan2

// The kernel's branch-free atan2 (Cephes rational approximation) against std::atan2 over
// every octant, near the range-reduction boundary tan(pi/8), at tiny and huge ratios and
// on the axes: within 2 ulp of the angle (or 2 ulp of pi/4 near zero).
TEST(BeamKernel, FastAtan2MatchesTheLibrary)
{
  Rng rng(77);
  const double ulp = std::numeric_limits<double>::epsilon();
  double worst = 0.0;
  auto check = [&](double y, double x) {
    const double want = std::atan2(y, x), got = membrane::detail::atan2_fast(y, x);
    const double err = std::fabs(got - want) / std::max(std::fabs(want), kPi / 4);
    worst = std::max(worst, err);
    EXPECT_LE(err, 2 * ulp) << "atan2(" << y << ", " << x << ")";
  };
  for (int i = 0; i < 200000; ++i) {
    const double a = rng.uniform(-kPi, kPi), r = std::exp(rng.uniform(-30.0, 30.0));
    check(r * std::sin(a), r * std::cos(a));
  }
  const double t8 = std::tan(kPi / 8);
  for (const double t : {t8, std::nextafter(t8, 0.0), std::nextafter(t8, 1.0), 1e-300, 1e-20, 1e-8,
                         0.66, 1.0, 1e8, 1e300})
    for (const double sx : {1.0, -1.0})
      for (const double sy : {1.0, -1.0}) {
        check(sy * t, sx);
        check(sy, sx * t);
      }
  for (const double v : {1.0, -1.0, 1e-300}) {
    check(0.0, v);
    check(v, 0.0);
  }
  EXPECT_EQ(membrane::detail::atan2_fast(0.0, 0.0), 0.0);
  EXPECT_GT(worst, 0.0);    // the comparison did see round-off differences
}

// --------------------------------------------------------------- 9. degenerate

TEST(BeamKernel, DegenerateReferenceIsRejected)
{
  const Quat id = {1.0, 0.0, 0.0, 0.0}, zero = {0.0, 0.0, 0.0, 0.0};
  const Vec3 z = {0.0, 0.0, 0.0}, ok = {1.0, 0.0, 0.0};
  const Vec3 bad = {std::nan(""), 0.0, 0.0};
  BeamReference ref;
  EXPECT_FALSE(membrane::beam_reference(z.data(), id.data(), id.data(), ref));
  EXPECT_FALSE(membrane::beam_reference(bad.data(), id.data(), id.data(), ref));
  EXPECT_FALSE(membrane::beam_reference(ok.data(), zero.data(), id.data(), ref));
  EXPECT_FALSE(membrane::beam_reference(ok.data(), id.data(), zero.data(), ref));
  EXPECT_TRUE(membrane::beam_reference(ok.data(), id.data(), id.data(), ref));
}

// ------------------------------------------------------------ 10. bonds in lanes

// The per-bond history row is the kernel's BeamHistory: stored and loaded exactly, with L0,
// b1, b2 and the twist where the rows of restart files have them.
TEST(BeamKernel, HistoryRowHoldsTheReferenceAndTheTwist)
{
  Rng rng(3);
  const Bond b = random_bond(rng, BeamTheory::euler, 0.5);
  const membrane::BeamHistory h{b.ref, 1.25};
  double row[membrane::kBeamHistorySize];
  membrane::beam_history_store(h, row);
  EXPECT_EQ(row[membrane::kBeamHistoryL0], b.ref.L0);
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(row[1 + 3 * a + c], b.ref.b1[a][c]);
      EXPECT_EQ(row[7 + 3 * a + c], b.ref.b2[a][c]);
    }
  EXPECT_EQ(row[membrane::kBeamHistoryTwist], 1.25);
  const membrane::BeamHistory back = membrane::beam_history_load(row);
  EXPECT_EQ(back.ref.L0, b.ref.L0);
  EXPECT_EQ(back.twist, 1.25);
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(back.ref.b1[a][c], b.ref.b1[a][c]);
      EXPECT_EQ(back.ref.b2[a][c], b.ref.b2[a][c]);
    }
}

// A bond for the lanes, with the twist of its previous evaluation and the tether length its
// stiffness was made with (the section is the tests' kE, kNu, kW, kH).
struct LaneCase {
  Bond b;
  double twist_prev;
  double Lmax;
};

// Every regime of the kernel's selects, for one theory: random bonds (end rotations to 143
// degrees), one end turned to 170 degrees about each axis, twists wound past pi (and back),
// tethers up to 0.03 % below Lmax and in compression, and small rotations (the series of
// bend_factor).
std::vector<LaneCase> lane_cases(BeamTheory theory)
{
  Rng rng(2718);
  std::vector<LaneCase> cases;
  for (int trial = 0; trial < 40; ++trial)
    cases.push_back({random_bond(rng, theory, trial % 2 ? 0.5 : 2.5), 0.0, 0.0});
  for (int axis = 0; axis < 3; ++axis)
    for (const double deg : {30.0, 90.0, 150.0, 170.0}) {
      Vec3 n = {0.0, 0.0, 0.0};
      n[axis] = 1.0;
      Bond b = rest_bond_along_x(1.0, theory);
      b.q2 = qaxis(n, deg * kPi / 180.0);
      cases.push_back({b, 0.0, 0.0});
    }
  for (const double deg : {200.0, 360.0, 540.0, 700.0, -400.0, -190.0}) {
    const double a = deg * kPi / 180.0;
    Bond b = rest_bond_along_x(1.0, theory);
    b.q1 = rng.rotation(0.2);
    b.q2 = qmul(rng.rotation(0.2), qaxis({1, 0, 0}, a));
    b.dx = add(b.dx, rng.in_ball(0.1));
    cases.push_back({b, a - std::copysign(5.0 * kPi / 180.0, a), 0.0});
  }
  const double Lmax = std::sqrt(3.0);
  for (const double strain : {-0.2, 0.01, 0.5, 0.73, 0.732}) {
    Bond b = rest_bond_along_x(1.0, theory, Lmax);
    b.dx = {1.0 + strain, 0.0, 0.0};
    b.q1 = rng.rotation(0.3);
    cases.push_back({b, 0.0, Lmax});
  }
  for (const double a : {1e-9, 1e-5, 1e-3}) {
    Bond b = rest_bond_along_x(1.0, theory);
    b.q1 = qaxis({0.3, 1.0, -0.6}, a);
    b.q2 = qaxis({-0.5, 0.2, 1.0}, a);
    cases.push_back({b, 0.0, 0.0});
  }
  return cases;
}

// The lanes as the style's bond loop runs them: compiled for each clone of
// MEMBRANE_TARGET_CLONES, run in the one this CPU selects.
MEMBRANE_TARGET_CLONES void compute_lanes(membrane::BeamLanes &lanes, BeamTheory theory)
{
  membrane::beam_compute_lanes(lanes, theory);
}

// beam_compute_lanes is the scalar beam_compute on every lane, with the stiffness of
// beam_stiffness, to round-off, in full blocks and in a last partial one (whose unused lanes
// repeat lane 0, as pad() says).
TEST(BeamKernel, LanesAreTheScalarKernel)
{
  constexpr int kLanes = membrane::kBeamLanes;
  const double eps = std::numeric_limits<double>::epsilon();
  const BeamSection sec = membrane::beam_section(kE, kNu, kW, kH);
  for (BeamTheory theory : kTheories) {
    const std::vector<LaneCase> cases = lane_cases(theory);
    ASSERT_NE(cases.size() % kLanes, 0u);    // a partial block is tested too
    membrane::BeamLanes lanes;
    for (size_t start = 0; start < cases.size(); start += kLanes) {
      const int count = static_cast<int>(std::min<size_t>(kLanes, cases.size() - start));
      for (int l = 0; l < count; ++l) {
        const LaneCase &c = cases[start + l];
        double row[membrane::kBeamHistorySize];
        membrane::beam_history_store({c.b.ref, c.twist_prev}, row);
        lanes.set(l, c.b.dx.data(), c.b.q1.data(), c.b.q2.data(), row, {sec, c.Lmax});
      }
      lanes.pad(count);
      compute_lanes(lanes, theory);
      for (int l = 0; l < kLanes; ++l) {
        const LaneCase &c = cases[start + (l < count ? l : 0)];
        BeamResult want;
        membrane::beam_compute(c.b.dx.data(), c.b.q1.data(), c.b.q2.data(), c.b.ref, c.b.k, want,
                               c.twist_prev);
        const BeamResult got = lanes.get(l);
        const double L0 = c.b.ref.L0;
        // scales, as in UndeformedIsStressFree: force, torque and energy of a unit strain
        const double F = c.b.k.k_axial * L0 + (c.b.k.kh_diag + c.b.k.kw_diag + c.b.k.k_twist) / L0;
        // near Lmax the axial law amplifies the round-off of 1 - s^2/R^2 by 1/(1 - s^2/R^2) (B5)
        const double s = std::max(want.stretch, 0.0);
        const double cond = 1.0 / (1.0 - s * s * c.b.k.tether_inv_range_sq);    // 1 untethered
        const double tol_f = 1e2 * eps * cond * std::max(F, norm(v3(want.f2)));
        const double tol_t = tol_f * L0;
        ASSERT_TRUE(std::isfinite(want.energy)) << "case " << start + l;
        EXPECT_NEAR(got.energy, want.energy, 1e2 * eps * std::max(F * L0, want.energy));
        EXPECT_NEAR(got.stretch, want.stretch, 1e2 * eps * L0);
        EXPECT_NEAR(got.twist, want.twist, 1e2 * eps * std::max(1.0, std::fabs(want.twist)));
        for (int a = 0; a < 2; ++a) {
          EXPECT_NEAR(got.theta_h[a], want.theta_h[a], 1e2 * eps);
          EXPECT_NEAR(got.theta_w[a], want.theta_w[a], 1e2 * eps);
        }
        EXPECT_LT(norm(sub(v3(got.f1), v3(want.f1))), tol_f) << "case " << start + l;
        EXPECT_LT(norm(sub(v3(got.f2), v3(want.f2))), tol_f) << "case " << start + l;
        EXPECT_LT(norm(sub(v3(got.t1), v3(want.t1))), tol_t) << "case " << start + l;
        EXPECT_LT(norm(sub(v3(got.t2), v3(want.t2))), tol_t) << "case " << start + l;
      }
    }
  }
}

}    // namespace
