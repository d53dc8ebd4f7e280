# SPDX-License-Identifier: GPL-2.0-only
"""Cost model of a MEMBRANE crumple on a cluster, from counts and times measured here.

Per rank and step (the slowest rank sets the pace; times in ns):

  (M1) T_step(P) = t_atom n_local,max(P) + t_ghost n_ghost(P) + T_net(P)
  (M2) n_local,max(P) = imbalance(P) N / P
  (M3) n_ghost(P) = n [prod_k (s_k + 2 r_c w_k) - prod_k s_k]: the atoms within the ghost
       cutoff r_c of a sub-box of sides s_k = L_k / p_k of the processor grid p_k, averaged
       over the ranks; w_k = 1 for a periodic box, (p_k - 1)/p_k for a shrink-wrapped one (the
       outer faces of the outer sub-boxes have no neighbour); n is the number density of the
       state (atoms per volume of the crumpled ball, or per area of the flat sheet, whose grid
       has p_z = 1 and s_z = 0: no ghosts across it)
  (M4) T_net(P) = m alpha + b n_ghost / beta + a ceil(log2 P) 2 alpha
       m = 2 messages per split dimension for the forward and 2 for the reverse exchange, b
       bytes per ghost and step (forward x, v, omega, quat: 13 doubles; reverse f, torque:
       6 doubles, newton on), a = 2 allreduces per step (fix membrane/box's sums and the
       neighbor check), each ceil(log2 P) rounds of two latencies

t_atom is the 1-rank time per atom-step of the crumple case; t_ghost the Comm time per step
and ghost at 2 ranks on this machine (shared memory: pack, copy, unpack); n_ghost of (M3) is
checked against the ghost counts LAMMPS reports at 1, 2 and 4 ranks. alpha, beta and the
imbalance are assumptions, stated where the model is printed.
"""

import math

import bench_harness
from membrane.io.params import ROW_HEIGHT  # noqa: E402  (from bench_harness.TOOLS)

TOOLS = bench_harness.TOOLS

BYTES_PER_GHOST = (13 + 6) * 8    # (M4) forward x v omega quat, reverse f torque
MESSAGES_PER_SPLIT_DIMENSION = 4  # (M4) two neighbours, forward and reverse
ALLREDUCES_PER_STEP = 2           # (M4)


def processor_grid(P, lengths):
    """LAMMPS's default grid (Comm::set_proc_grid, ProcMap::onelevel_grid) for P ranks on a
    box of `lengths`: the factorisation p_x p_y p_z = P with the smallest surface area of a
    sub-box; a length of 0 (a flat sheet, as thin as its box) takes p = 1, and its grids, of
    equal area, are told apart by the perimeter of the sub-box (the area of its thin sides)."""
    best, best_area = None, None
    for px in range(1, P + 1):
        if P % px:
            continue
        for py in range(1, P // px + 1):
            if (P // px) % py:
                continue
            pz = P // (px * py)
            grid = (px, py, pz)
            if any(p > 1 and L == 0 for p, L in zip(grid, lengths)):
                continue
            s = [L / p for L, p in zip(lengths, grid)]
            area = (s[0] * s[1] + s[0] * s[2] + s[1] * s[2], sum(s))
            if best_area is None or area < best_area:
                best, best_area = grid, area
    return best


def ghosts(P, lengths, density, cutoff, grid=None, periodic=False):
    """(M3): ghost atoms per rank of a uniform state of `density` in a box of `lengths`
    (a zero length: a 2-d state, density per area); a periodic box has ghosts across every
    face, a shrink-wrapped one only across faces between ranks."""
    grid = grid or processor_grid(P, lengths)
    inner, outer = 1.0, 1.0
    for L, p in zip(lengths, grid):
        if L == 0:
            continue
        s = L / p
        inner *= s
        outer *= s + 2.0 * cutoff * (1.0 if periodic else (p - 1.0) / p)
    return density * (outer - inner)


def network_ns(P, grid, n_ghost, alpha_ns, beta_bytes_per_ns):
    """(M4) in ns."""
    if P == 1:
        return 0.0
    split = sum(1 for p in grid if p > 1)
    return (MESSAGES_PER_SPLIT_DIMENSION * split * alpha_ns
            + BYTES_PER_GHOST * n_ghost / beta_bytes_per_ns
            + ALLREDUCES_PER_STEP * math.ceil(math.log2(P)) * 2.0 * alpha_ns)


def step_ns(P, N, lengths, density, cutoff, t_atom, t_ghost, alpha_ns, beta_bytes_per_ns,
            imbalance=1.0):
    """(M1) per step, with its parts."""
    grid = processor_grid(P, lengths)
    n_ghost = ghosts(P, lengths, density, cutoff, grid) if P > 1 else 0.0
    n_local = imbalance * N / P
    parts = {"grid": grid, "local": n_local, "ghosts": n_ghost,
             "atoms_ns": t_atom * n_local, "ghosts_ns": t_ghost * n_ghost,
             "network_ns": network_ns(P, grid, n_ghost, alpha_ns, beta_bytes_per_ns)}
    parts["step_ns"] = parts["atoms_ns"] + parts["ghosts_ns"] + parts["network_ns"]
    parts["efficiency"] = t_atom * N / (P * parts["step_ns"])
    return parts


def sheet_state(W, d=1.0):
    """The flat sheet of the benchmarks, bench/in.beam.sheet (W columns of spacing d, ny =
    round(W / (sqrt(3)/2)) rows: its own lattice, not membrane/sheet's grid of
    membrane.io.params.sheet_grid): atoms, box lengths, density per area."""
    rows = round(W / ROW_HEIGHT)
    N = W * rows
    lengths = (W * d, rows * d * ROW_HEIGHT, 0.0)
    return N, lengths, N / (lengths[0] * lengths[1])


def crumpled_state(N, phi, d=1.0):
    """N spheres of diameter d crumpled to solid fraction phi of a cube: box lengths, density."""
    X = (N * math.pi * d ** 3 / 6.0 / phi) ** (1.0 / 3.0)
    return (X, X, X), N / X ** 3
