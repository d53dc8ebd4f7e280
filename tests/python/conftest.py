# SPDX-License-Identifier: GPL-2.0-only
"""Put tools/ on sys.path so that ``import membrane`` finds the analysis package."""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
