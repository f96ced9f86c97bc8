#!/usr/bin/env bash
# Fresh machine to first result: installs the Debian packages, builds (Release), and runs the main
# job on its built-in default (the 21x3x3 pipe under a bent constraint), writing out/minimize.json,
# then checks the paper's cable-and-frame scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then
  bash tools/install-deps.sh
else
  sudo bash tools/install-deps.sh
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j"$jobs" --target defvol
build/release/bin/defvol minimize --json out/minimize.json
build/release/bin/defvol check scenarios/cable_frame.yaml --json out/check.json
