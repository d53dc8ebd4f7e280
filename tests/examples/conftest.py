# SPDX-License-Identifier: GPL-2.0-only
"""The helpers of tests/common/lmp_decks.py for the example tests (`from conftest import ...`),
and its lmp fixture."""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "common"))

from lmp_decks import (SOURCE, assert_balance_at_every_row,  # noqa: E402
                       assert_energy_balance, assert_force_rises, assert_frames_the_sheet,
                       example_thermo, figure_root, lmp, run_example, run_lmp)

__all__ = ["SOURCE", "assert_balance_at_every_row", "assert_energy_balance",
           "assert_force_rises", "assert_frames_the_sheet", "example_thermo", "figure_root",
           "lmp", "run_example", "run_lmp"]
