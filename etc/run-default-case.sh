#!/usr/bin/env bash
# The main job: set up and build (etc/setup.sh), then run the default case,
# cases/damBreak (Martin & Moyce's collapsing water column, twoPhase), and
# say where its results are.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/etc/setup.sh"
"$here/build/bin/numels" run "$here/cases/damBreak" "$@"
echo "results: $here/cases/damBreak/output (open case.pvd in ParaView; history/solver.csv per step)"
