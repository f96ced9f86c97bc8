#!/usr/bin/env bash
# Fresh machine to first result: installs the Debian packages, builds (Release), and runs the main
# command on its built-in default: `defvol run` plans the paper's cable around the window frame and
# renders it headlessly into out/cable_frame/ (snapshots.png, frames/, animation.mp4, path.json,
# report.json).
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
build/release/bin/defvol run --out out/cable_frame
# ffmpeg is installed above, so the MP4 is part of the promise: say so if it is missing.
if [ ! -s out/cable_frame/animation.mp4 ]; then
  echo "quickstart.sh: out/cable_frame/animation.mp4 was not made (see ffmpeg's message above)" >&2
  exit 1
fi
