# SPDX-License-Identifier: GPL-2.0-only
"""Layer 2 of :mod:`membrane`: fits, distributions and ensemble statistics (numbers only)."""
