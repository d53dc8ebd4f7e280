#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Fig. 5: run the deck into examples/fig5/results and make the figure there.
#   ./run.sh            quick variant, 1 rank
#   ./run.sh full 8     full variant on 8 ranks (mpirun)
exec "$(dirname "$0")/../run_figure.sh" fig5 "$@"
