# SPDX-License-Identifier: GPL-2.0-only
"""Layer 4 of :mod:`membrane`: which inputs make which figure (:mod:`membrane.figures.make`)."""
