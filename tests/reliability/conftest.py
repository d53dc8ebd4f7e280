# SPDX-License-Identifier: GPL-2.0-only
"""The helpers of tests/common/lmp_decks.py for the reliability tests (`from conftest import
...`), and its lmp fixture."""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "common"))

from lmp_decks import SOURCE, lmp, mpirun, run_lmp  # noqa: E402

__all__ = ["SOURCE", "lmp", "mpirun", "run_lmp"]
