# SPDX-License-Identifier: GPL-2.0-only
"""MEMBRANE analysis tools: reading LAMMPS output and the measures of the paper.

Modules are small and each has a command-line entry (``python3 -m membrane.<layer>.<module>
--help``). Run them with Debian's interpreter, /usr/bin/python3, which has numpy, scipy,
matplotlib and MDAnalysis; put ``tools/`` on PYTHONPATH.

Layers, from the bottom; a module imports only from its own layer and those below it, and the
imports have no cycle (tests/static/check_layers.py checks both, imports inside functions
included):

0. :mod:`membrane.paper` -- the paper's numbers and claims, importing nothing of the package.
1. ``membrane.io`` -- LAMMPS's files and ours: :mod:`~membrane.io.params` (the one reader of a
   run's parameter record and of the parameter files), :mod:`~membrane.io.thermo` (the one reader of
   thermo tables), :mod:`~membrane.io.dumps` (the one reader of dump headers; local dumps,
   data files), :mod:`~membrane.io.dumpreader` (the MDAnalysis reader of atom dumps),
   :mod:`~membrane.io.universe` (an MDAnalysis Universe of a sheet), :mod:`~membrane.io.output`
   (the PNG + SVG + JSON files every figure command writes, command-line errors).
2. ``membrane.stats`` -- numbers from numbers, nothing of LAMMPS: :mod:`~membrane.stats.fits`,
   :mod:`~membrane.stats.distributions`, :mod:`~membrane.stats.ensemble` (mean and interval
   over seeds), :mod:`~membrane.stats.curves` (the seeds' curves on one grid and their band),
   :mod:`~membrane.stats.ensemble_compare`.
3. ``membrane.measures`` -- the paper's quantities from run outputs, each with its panel:
   the MDAnalysis analyses (:mod:`~membrane.measures.analysis` their base,
   :mod:`~membrane.measures.bending`, :mod:`~membrane.measures.heightfield`,
   :mod:`~membrane.measures.contact_energies`, :mod:`~membrane.measures.ridges`,
   :mod:`~membrane.measures.ridge_network`) and the
   measures of a log or dump (:mod:`~membrane.measures.wrinkles`,
   :mod:`~membrane.measures.stiffness`, :mod:`~membrane.measures.energy`,
   :mod:`~membrane.measures.contacts`), and :mod:`~membrane.measures.beam` (the beam section
   of the kernel, B9).
4. ``membrane.figures`` -- which inputs make which figure of the paper:
   :mod:`~membrane.figures.make` (the registry of the figures, ``REGISTRY``, and every figure
   from a folder of outputs),
   :mod:`~membrane.figures.snapshots` (Fig. 1's contact sheet of images).
5. ``membrane.workflow`` -- runs and documents: :mod:`~membrane.workflow.runs` (checkpoints,
   continuing, stitching, a figure from a run folder), :mod:`~membrane.workflow.report`
   (doc/REPRODUCTION.md), :mod:`~membrane.workflow.calibration` (doc/CALIBRATION.md),
   :mod:`~membrane.workflow.ratescan`.

On top, imported by no module of the package: :mod:`membrane.mda`, the one import a user
needs for the MDAnalysis side (``from membrane import mda``: ``mda.universe``,
``mda.LocalBending``, ...).
And above it :mod:`membrane.cli`, the ``membrane`` command: a subcommand per figure of the
registry and per command module (``membrane --help``).

Why these layers: reading files must not need the measures (a log is read the same way by the
stitcher, the figures, the bench and the tests), statistics must not need files, a measure
must not know which figure uses it, and the figure table and the run workflow sit on top of
all that. The cycle that used to run through the flat package (analysis -> mda -> bending ->
analysis, hidden in imports inside functions) is gone: the Universe builder (io) no longer
imports the measures; only the face :mod:`membrane.mda` does.
"""
