"""MEMBRANE analysis tools: reading LAMMPS output and the measures of the paper.

Modules are small and each has a command-line entry (``python3 -m membrane.<module> --help``).
Run them with Debian's interpreter, /usr/bin/python3, which has numpy, scipy, matplotlib
and MDAnalysis; put ``tools/`` on PYTHONPATH.
"""
