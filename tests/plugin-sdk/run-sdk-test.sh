#!/usr/bin/env bash
# The plugin SDK end to end: install numels from BUILD_DIR, build this folder's
# plugins against the installed package, list the rudder force model from
# NUMELS_PLUGIN_PATH and check its numbers, and run cases/pluginDemo with the
# installed numels loading the minmod plugin by name.
#   run-sdk-test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1; build=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/install" >/dev/null
cmake -S "$src/tests/plugin-sdk" -B "$work/sdk" -G Ninja -DCMAKE_PREFIX_PATH="$work/install" >/dev/null
cmake --build "$work/sdk" >/dev/null
cp -r "$src/cases/pluginDemo" "$work/case"
NUMELS_PLUGIN_PATH="$work/sdk" "$work/install/bin/numels" list convection minmod | grep -q "out-of-tree example plugin" || {
  echo "minmod is not listed"; exit 1; }
# The rudder: listed with its parameters from NUMELS_PLUGIN_PATH, and its numbers against hand values.
NUMELS_PLUGIN_PATH="$work/sdk" "$work/install/bin/numels" list force rudder > "$work/rudder.txt" || {
  echo "numels list force rudder failed"; cat "$work/rudder.txt"; exit 1; }
for expected in "force rudder: .*out-of-tree example plugin.*libnumels_rudder.so" "^  aspectRatio " "^  zeroLiftDrag "; do
  grep -Eq -- "$expected" "$work/rudder.txt" || { echo "numels list force rudder: no line matching /$expected/"; cat "$work/rudder.txt"; exit 1; }
done
NUMELS_PLUGIN_PATH="$work/sdk" "$work/install/bin/numels" list force > "$work/forces.txt"
grep -q "^  rudder .*libnumels_rudder.so" "$work/forces.txt" || { echo "numels list force does not list rudder"; cat "$work/forces.txt"; exit 1; }
"$work/sdk/rudder-check" || { echo "the rudder's numbers are wrong"; exit 1; }
"$work/install/bin/numels" run "$work/case" "--set=plugins=[\"$work/sdk/libnumels_minmod.so\"]" > "$work/run.txt"
grep -q "scheme minmod" "$work/case/output/log.txt" || { echo "the run did not use minmod"; cat "$work/run.txt"; exit 1; }
ls "$work/case/output/vtk/"*.vtu >/dev/null
echo "plugins built out of tree, listed, loaded by name and run; rudder numbers checked"
