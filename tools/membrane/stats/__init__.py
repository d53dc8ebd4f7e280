"""Layer 2 of :mod:`membrane`: fits, distributions and ensemble statistics (numbers only)."""
