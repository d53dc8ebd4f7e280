# SPDX-License-Identifier: GPL-2.0-only
"""Layer 1 of :mod:`membrane`: LAMMPS's logs, dumps and data files, and the files we write."""
