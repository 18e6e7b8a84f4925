#!/usr/bin/env bash
# The main job: set up and build (etc/setup.sh), then run the default case,
# cases/floatingBox (a box released off its equilibrium in open water, the
# mesh moving with it: twoPhase with a free body), and say where its results are.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/etc/setup.sh"
"$here/build/bin/numels" run "$here/cases/floatingBox" "$@"
echo "results: $here/cases/floatingBox/output (open case.pvd in ParaView; history/box.csv per step)"
