/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   MEMBRANE package: elasto-plastic beam, physics kernel
   (bond_coeff N E nu w h [tether Lmax] plastic sigma_y [hardening H]).

   Header-only, no LAMMPS includes (the contract of membrane_kernel_defs.h). The beam
   of membrane_beam_kernel.h with plastic hinges: its six generalised strains gain
   plastic parts, kept per bond by the caller and updated here at every evaluation.
   Physics: doc/design.rst, section "Plastic beam"; tags (P1)-(P5):

   (P1) Strains q = (s, phi, theta_h1, theta_h2, theta_w1, theta_w2) of (B4), (B5);
        q = q_e + q_p, q_p the plastic strains. Energy
        U = U_el(q - q_p) + (H/2) sum_c k_c q_p,c^2,
        U_el the elastic beam's (B5), k_c = (k_axial, k_twist, Kh_11, Kh_22, Kw_11, Kw_22)
        its diagonal stiffnesses (B5)-(B7), H the hardening modulus as a fraction of E:
        linear kinematic hardening (Prager), whose stored energy is the second term.
   (P2) Generalised forces Q_c = dU_el/dq_e,c (N, M_t, M_h,a, M_w,a) and relative
        forces xi_c = Q_c - H k_c q_p,c (the back force of kinematic hardening).
   (P3) Yield, one surface per component: |xi_c| <= Y_c, with the fully plastic
        resultants of the w x h rectangle, yield stress sigma_y:
        N_p = sigma_y w h; M_p,h = sigma_y w h^2/4 (about e2: h across the bending),
        M_p,w = sigma_y h w^2/4; T_p = tau_y b^2 (3a - b)/6, a = max(w, h),
        b = min(w, h), tau_y = sigma_y/sqrt(3) (von Mises), the sand-heap torque of a
        rectangle (A. Nadai, Theory of Flow and Fracture of Solids, 1950, vol. 1, ch. 35).
   (P4) Return mapping (backward Euler: the closest point of the yield set in the
        energy norm), at every evaluation, with the geometry fixed:
        one component, linear law (twist; axial without tether or in compression):
          dq_p = sign(xi) (|xi| - Y)/((1 + H) k);
        axial with a tether: Newton on N(s - q_p,s - d) - H k (q_p,s + d) = sign(xi) N_p,
          convex and decreasing in d, so monotone from d = 0 (kAxialNewtonSteps);
        the two ends of a bending plane, coupled by K = [[k, o], [o, k]] of (B6), (B7):
          xi = xi_trial - [[(1 + H) k, o], [o, (1 + H) k]] dq_p, and of the seven active
          sets (none; one end, at the sign of its trial force; both ends, at +-Y) the one
          that satisfies the Kuhn-Tucker conditions (unique: the matrix is positive
          definite).
        Yield is |xi| > Y (1 + kYieldTolerance), so that a second evaluation at the
        same geometry changes nothing (the first left |xi| = Y to round-off).
   (P5) Dissipation of an evaluation dE_p = sum_c Y_c |dq_p,c| (= xi . dq_p on the
        yield surface); W_ext = E_b + ... + E_p with E_p the sum of the bonds' dE_p.
------------------------------------------------------------------------- */

#ifndef MEMBRANE_PLASTIC_KERNEL_H
#define MEMBRANE_PLASTIC_KERNEL_H

#include "membrane_beam_kernel.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>

namespace membrane {

// (P4) relative margin of the yield test: above round-off of a returned state, far below
// any plastic increment that matters
constexpr double kYieldTolerance = 1.0e-12;
// (P4) Newton steps of the tethered axial return: quadratic from d = 0; the tether law is
// within 1e-3 of the linear one at the stretches where a sheet yields, and 6 steps reach
// round-off from a start 50 % off
constexpr int kAxialNewtonSteps = 6;
// (P3) von Mises: shear yield stress over tensile yield stress
const double kVonMisesShear = 1.0 / std::sqrt(3.0);

// The fully plastic resultants (P3) and the hardening modulus H of (P1), per bond type.
struct BeamYield {
  double N, T, Mh, Mw;    // N_p, T_p, M_p,h, M_p,w
  double H;               // hardening modulus / E (0: perfectly plastic)
};

// (P3) from sigma_y, H and the section's w and h.
inline BeamYield beam_yield(double sigma_y, double H, double w, double h)
{
  const double a = std::max(w, h), b = std::min(w, h);
  const double tau_y = kVonMisesShear * sigma_y;
  return {sigma_y * w * h, tau_y * b * b * (3.0 * a - b) / 6.0, sigma_y * w * h * h / 4.0,
          sigma_y * h * w * w / 4.0, H};
}

// What an elasto-plastic bond keeps beyond the elastic beam's row: its plastic strains
// (P1) and the dissipation it has accumulated (P5).
struct BeamPlasticState {
  detail::BeamStrains strain;    // q_p: s, phi, theta_h[2], theta_w[2]
  double dissipation;            // E_p of the bond
};

// The row of an elasto-plastic bond: the elastic beam's row (BeamHistory, first, so that
// every offset of the elastic row holds), then its plastic state.
struct BeamPlasticHistory {
  BeamHistory beam;
  BeamPlasticState plastic;
};
constexpr int kBeamPlasticHistorySize = sizeof(BeamPlasticHistory) / sizeof(double);
constexpr int kBeamPlasticStateOffset = offsetof(BeamPlasticHistory, plastic) / sizeof(double);
constexpr int kBeamPlasticDissipation =
    offsetof(BeamPlasticHistory, plastic.dissipation) / sizeof(double);
static_assert(std::is_standard_layout<BeamPlasticHistory>::value &&
                  std::is_trivially_copyable<BeamPlasticHistory>::value,
              "BeamPlasticHistory is copied to and from rows of doubles");
static_assert(kBeamPlasticStateOffset == kBeamHistorySize && kBeamPlasticHistorySize == 21 &&
                  kBeamPlasticDissipation == 20,
              "the plastic row: the elastic row, six plastic strains, the dissipation");

namespace detail {

  // dN/ds of the axial law (B5): k_axial g^2 (1 + 4 y2 g) in tension with a tether
  // (y2 = s^2/R^2, g = 1/(1 - y2)), k_axial otherwise.
  MEMBRANE_INLINE double axial_stiffness(double s, const BeamStiffness &k)
  {
    const double sp = std::max(s, 0.0);
    const double y2 = sp * sp * k.tether_inv_range_sq;
    const double g = 1.0 / (1.0 - y2);
    return k.k_axial * g * g * (1.0 + 4.0 * y2 * g);
  }

  // The return mapping is written with selects, not branches: beam_compute_plastic_lanes
  // runs it on kBeamLanes bonds at once, vectorised as beam_compute_lanes is.

  // (P4) one component with a linear law of stiffness k: the new plastic strain from the
  // trial relative force xi (the plastic strain p held).
  MEMBRANE_INLINE double return_linear(double xi, double p, double k, double Y, double H)
  {
    const double excess = std::fabs(xi) - Y;
    const bool yields = excess > kYieldTolerance * Y;
    return yields ? p + std::copysign(excess, xi) / ((1.0 + H) * k) : p;
  }

  // (P4) the axial component: new plastic stretch of total stretch s, plastic stretch p.
  // Past the tether (elastic stretch at R or beyond) the trial force is unbounded: it yields
  // in tension, and Newton starts from the elastic stretch of the linear law.
  MEMBRANE_INLINE double return_axial(double s, double p, const BeamStiffness &k,
                                      const BeamYield &Y)
  {
    const double Hk = Y.H * k.k_axial;
    const double se = s - p;
    const double sp = std::max(se, 0.0);
    const bool beyond = sp * sp * k.tether_inv_range_sq >= 1.0;
    double U, N;
    axial_law(beyond ? 0.0 : se, k, U, N);
    const double xi = beyond ? 2.0 * Y.N + Hk * p : N - Hk * p;
    const bool yields = std::fabs(xi) - Y.N > kYieldTolerance * Y.N;
    const double target = std::copysign(Y.N, xi);
    double d = beyond ? se - Y.N / k.k_axial : 0.0;    // d of (P4)
    for (int it = 0; it < kAxialNewtonSteps; ++it) {
      axial_law(se - d, k, U, N);
      const double f = N - Hk * (p + d) - target;
      d += f / (axial_stiffness(se - d, k) + Hk);
    }
    return yields ? p + d : p;
  }

  // (P4) a bending plane: the ends' trial relative forces x0, x1 (plastic strains held),
  // diagonal stiffness kd, coupling ko, limit Y, hardening H; the increments d0, d1. Every
  // select tests one comparison, which the vectoriser takes as a mask (a test of two bools
  // joined it does not).
  MEMBRANE_INLINE void return_pair(double x0, double x1, double kd, double ko, double Y, double H,
                                   double &d0, double &d1)
  {
    const double a = (1.0 + H) * kd, lim = Y * (1.0 + kYieldTolerance);
    const double ax0 = std::fabs(x0), ax1 = std::fabs(x1);
    // both ends at +-Y: d = A^-1 (x - sigma Y), A = [[a, ko], [ko, a]]; of the four signs the
    // one with sigma_a d_a >= 0 at both ends (Kuhn-Tucker), found as the least violation
    const double inv_det = 1.0 / (a * a - ko * ko);
    double b0 = 0.0, b1 = 0.0, worst = HUGE_VAL;
    for (int c = 0; c < 4; ++c) {
      const double s0 = (c & 1) ? 1.0 : -1.0, s1 = (c & 2) ? 1.0 : -1.0;
      const double r0 = x0 - s0 * Y, r1 = x1 - s1 * Y;
      const double e0 = (a * r0 - ko * r1) * inv_det, e1 = (a * r1 - ko * r0) * inv_det;
      const double viol = std::max(-s0 * e0, -s1 * e1);
      const bool better = viol < worst;
      b0 = better ? e0 : b0;
      b1 = better ? e1 : b1;
      worst = better ? viol : worst;
    }
    // one end on its surface, at the sign of its trial force, the other inside: it overrides
    // both (end 0 first)
    const double a0 = (x0 - std::copysign(Y, x0)) / a, a1 = (x1 - std::copysign(Y, x1)) / a;
    const double inside1 = std::fabs(x1 - ko * a0), inside0 = std::fabs(x0 - ko * a1);
    const double o1_0 = inside0 <= lim ? 0.0 : b0, o1_1 = inside0 <= lim ? a1 : b1;
    b0 = ax1 > Y ? o1_0 : b0;
    b1 = ax1 > Y ? o1_1 : b1;
    const double o0_0 = inside1 <= lim ? a0 : b0, o0_1 = inside1 <= lim ? 0.0 : b1;
    b0 = ax0 > Y ? o0_0 : b0;
    b1 = ax0 > Y ? o0_1 : b1;
    // elastic when both are inside
    const double amax = std::max(ax0, ax1);
    d0 = amax > lim ? b0 : 0.0;
    d1 = amax > lim ? b1 : 0.0;
  }

  // (P2) a bending plane's trial relative forces, (P4) its return: plastic angles pq of the
  // total angles qq, updated; returns the plane's dissipation (P5).
  MEMBRANE_INLINE double return_plane(double pq[2], const double qq[2], double kd, double ko,
                                      double Y, double H)
  {
    const double e0 = qq[0] - pq[0], e1 = qq[1] - pq[1];
    const double x0 = kd * e0 + ko * e1 - H * kd * pq[0];
    const double x1 = ko * e0 + kd * e1 - H * kd * pq[1];
    double d0, d1;
    return_pair(x0, x1, kd, ko, Y, H, d0, d1);
    pq[0] += d0;
    pq[1] += d1;
    return Y * (std::fabs(d0) + std::fabs(d1));
  }

  // (P2)-(P4) on the strains q: the new plastic state (dissipation added, P5) from `state`.
  MEMBRANE_INLINE void return_map(const BeamStrains &q, const BeamStiffness &k, const BeamYield &Y,
                                  BeamPlasticState &state)
  {
    BeamStrains &p = state.strain;
    const double H = Y.H;
    const double ps = return_axial(q.s, p.s, k, Y);
    const double xt = k.k_twist * (q.phi - p.phi) - H * k.k_twist * p.phi;
    const double pt = return_linear(xt, p.phi, k.k_twist, Y.T, H);
    double dE = Y.N * std::fabs(ps - p.s) + Y.T * std::fabs(pt - p.phi);
    p.s = ps;
    p.phi = pt;
    dE += return_plane(p.th, q.th, k.kh_diag, k.kh_off, Y.Mh, H);
    dE += return_plane(p.tw, q.tw, k.kw_diag, k.kw_off, Y.Mw, H);
    state.dissipation += dE;
  }

  // (P1) stored energy of hardening of the plastic strains p.
  MEMBRANE_INLINE double hardening_energy(const BeamStrains &p, const BeamStiffness &k, double H)
  {
    return 0.5 * H *
        (k.k_axial * p.s * p.s + k.k_twist * p.phi * p.phi +
         k.kh_diag * (p.th[0] * p.th[0] + p.th[1] * p.th[1]) +
         k.kw_diag * (p.tw[0] * p.tw[0] + p.tw[1] * p.tw[1]));
  }

  MEMBRANE_INLINE BeamStrains elastic_strains(const BeamStrains &q, const BeamStrains &p)
  {
    return {q.s - p.s,
            q.phi - p.phi,
            {q.th[0] - p.th[0], q.th[1] - p.th[1]},
            {q.tw[0] - p.tw[0], q.tw[1] - p.tw[1]}};
  }

}    // namespace detail

// The elasto-plastic beam: beam_compute's inputs and preconditions (the tether's on the
// elastic stretch), the type's yield (P3) and the bond's plastic state, which the return
// mapping (P4) updates in place (dissipation added, P5). Energy (P1), forces and torques
// -dU/dx at the new plastic strains (B8). With q_p = 0 and no yield the numbers are
// beam_compute's.
MEMBRANE_INLINE void beam_compute_plastic(const double dx[3], const Rotation &R1,
                                          const Rotation &R2, const BeamReference &ref,
                                          const BeamStiffness &k, const BeamYield &Y,
                                          BeamPlasticState &state, BeamResult &r,
                                          double twist_prev = 0.0)
{
  using namespace detail;
  BeamKinematics kin;
  beam_kinematics(dx, R1, R2, ref, twist_prev, kin);
  const BeamStrains q = strains_of(kin);
  return_map(q, k, Y, state);
  const BeamStrains e = elastic_strains(q, state.strain);
  BeamMoments M;
  double U_axial, N;
  axial_law(e.s, k, U_axial, N);
  r.energy = U_axial + elastic_moments(e, k, M) + hardening_energy(state.strain, k, Y.H);
  store_measures(kin, ref.L0, r);
  beam_gradient(kin, M, N, r);
}

MEMBRANE_INLINE void beam_compute_plastic(const double dx[3], const double q1[4],
                                          const double q2[4], const BeamReference &ref,
                                          const BeamStiffness &k, const BeamYield &Y,
                                          BeamPlasticState &state, BeamResult &r,
                                          double twist_prev = 0.0)
{
  beam_compute_plastic(dx, beam_rotation(q1), beam_rotation(q2), ref, k, Y, state, r, twist_prev);
}

inline BeamPlasticHistory beam_plastic_history_load(const double *row)
{
  BeamPlasticHistory h;
  std::memcpy(&h, row, sizeof h);
  return h;
}
inline void beam_plastic_history_store(const BeamPlasticHistory &h, double *row)
{
  std::memcpy(row, &h, sizeof h);
}

// Elasto-plastic bonds in lanes, as BeamLanes (membrane_beam_kernel.h) for elastic ones: the
// same columns, and the plastic state and the type's yield of each lane.
struct BeamPlasticLanes : BeamLanes {
  detail::LaneColumns<BeamPlasticState> state;
  detail::LaneColumns<BeamYield> yield;

  // Lane l: BeamLanes::set with the bond's whole row (kBeamPlasticHistorySize doubles) and
  // the type's yield.
  MEMBRANE_INLINE void set(int l, const double *d, const double *quat1, const double *quat2,
                           const double *history_row, const BeamCoefficients &c, const BeamYield &y)
  {
    BeamLanes::set(l, d, quat1, quat2, history_row, c);
    detail::put_row<BeamPlasticState>(history_row + kBeamPlasticStateOffset, state, l);
    detail::put_lane(y, yield, l);
  }
  MEMBRANE_INLINE void pad(int count)
  {
    BeamLanes::pad(count);
    for (int l = count; l < kBeamLanes; ++l) {
      detail::copy_lane<BeamPlasticState>(state, 0, l);
      detail::copy_lane<BeamYield>(yield, 0, l);
    }
  }
  // the lane's plastic state after beam_compute_plastic_lanes
  MEMBRANE_INLINE BeamPlasticState get_state(int l) const
  {
    return detail::take_lane<BeamPlasticState>(state, l);
  }
};

namespace detail {
  // one elasto-plastic lane: beam_compute_plastic with the lane's yield, its plastic state
  // updated in its column (P4), (P5)
  struct PlasticLaneKernel {
    MEMBRANE_INLINE void operator()(BeamPlasticLanes &b, int l, const BeamLanes::Vec3 &dx,
                                    const BeamLanes::Quat &q1, const BeamLanes::Quat &q2,
                                    const BeamHistory &h, const BeamStiffness &k,
                                    BeamResult &r) const
    {
      const BeamYield y = take_lane<BeamYield>(b.yield, l);
      BeamPlasticState st = take_lane<BeamPlasticState>(b.state, l);
      beam_compute_plastic(dx.data(), q1.data(), q2.data(), h.ref, k, y, st, r, h.twist);
      put_lane(st, b.state, l);
    }
  };
}    // namespace detail

// beam_compute_plastic on every lane of b (its state column updated), with the stiffness of
// beam_stiffness(section, L0, theory, Lmax): the lane loop of beam_compute_lanes.
MEMBRANE_INLINE void beam_compute_plastic_lanes(BeamPlasticLanes &b, BeamTheory theory)
{
  beam_lanes_loop(b, theory, detail::PlasticLaneKernel{});
}

}    // namespace membrane

#endif
