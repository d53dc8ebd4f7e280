# SPDX-License-Identifier: GPL-2.0-only
"""bench/cost_model.py against closed forms: LAMMPS's processor grids, the ghost shell (M3),
and the parts of a step (M1, M4)."""

import math
import os
import pathlib
import sys

import pytest

SOURCE = pathlib.Path(os.environ.get("MEMBRANE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
sys.path.insert(0, str(SOURCE / "bench"))
sys.path.insert(0, str(SOURCE / "tools"))
import cost_model  # noqa: E402


@pytest.mark.parametrize("P, lengths, grid", [
    (1, (10, 10, 10), (1, 1, 1)),
    (8, (10, 10, 10), (2, 2, 2)),
    (2, (10, 20, 30), (1, 1, 2)),       # the longest side is cut
    (4, (10, 10, 0), (2, 2, 1)),        # a flat sheet: p_z = 1, square sub-boxes
    (4, (40, 10, 0), (4, 1, 1)),
    (64, (20, 20, 20), (4, 4, 4)),
])
def test_processor_grid(P, lengths, grid):
    assert cost_model.processor_grid(P, lengths) == grid


def test_ghost_shell_of_two_halves():
    # a cube of side L cut in two along z: each half has the other's slab of thickness r_c
    # (shrink-wrapped), or a shell across all its faces (periodic)
    L, n, rc = 10.0, 0.9, 1.5
    assert cost_model.ghosts(2, (L, L, L), n, rc) == pytest.approx(n * L * L * rc)
    assert cost_model.ghosts(2, (L, L, L), n, rc, periodic=True) == pytest.approx(
        n * ((L + 2 * rc) ** 2 * (L / 2 + 2 * rc) - L * L * L / 2))


def test_flat_sheet_cut_in_four():
    # a W x H sheet of areal density n cut 2 x 2: each quarter sees a strip of width r_c along
    # its two inner edges
    W, H, n, rc = 20.0, 10.0, 1.1, 2.0
    expected = n * ((W / 2 + rc) * (H / 2 + rc) - W * H / 4)
    assert cost_model.ghosts(4, (W, H, 0.0), n, rc) == pytest.approx(expected)


def test_one_rank_has_no_ghosts_and_no_network():
    parts = cost_model.step_ns(1, 1000, (10, 10, 10), 1.0, 3.5, t_atom=200.0, t_ghost=50.0,
                               alpha_ns=2000.0, beta_bytes_per_ns=5.0)
    assert parts["ghosts"] == 0 and parts["network_ns"] == 0
    assert parts["step_ns"] == pytest.approx(200.0 * 1000) and parts["efficiency"] == 1.0


def test_network_time_of_a_cube_in_eight():
    P, grid, ghosts = 8, (2, 2, 2), 1000.0
    alpha, beta = 2000.0, 5.0
    expected = (4 * 3 * alpha + cost_model.BYTES_PER_GHOST * ghosts / beta
                + 2 * math.ceil(math.log2(P)) * 2 * alpha)
    assert cost_model.network_ns(P, grid, ghosts, alpha, beta) == pytest.approx(expected)


def test_states():
    N, lengths, density = cost_model.sheet_state(40)
    assert N == 40 * 46 and lengths[2] == 0.0
    assert density == pytest.approx(2 / math.sqrt(3.0), rel=0.02)    # triangular lattice, d = 1
    (X, _, _), n = cost_model.crumpled_state(1000, 0.5)
    assert 1000 * math.pi / 6 / X ** 3 == pytest.approx(0.5) and n == pytest.approx(1000 / X ** 3)
