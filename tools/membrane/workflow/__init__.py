# SPDX-License-Identifier: GPL-2.0-only
"""Layer 5 of :mod:`membrane`: long runs, the reproduction report and the calibration table."""
