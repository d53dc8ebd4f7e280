# SPDX-License-Identifier: GPL-2.0-only
"""Layer 3 of :mod:`membrane`: the paper's quantities from run outputs, each with its panel."""
