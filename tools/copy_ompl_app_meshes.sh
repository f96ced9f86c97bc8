#!/usr/bin/env bash
# Copies the OMPL.app meshes that scenarios/ompl_app/ and scenarios/ompl_app_check/ use from your
# own copy of OMPL.app into assets/ompl_app/. They are not shipped with defvol: OMPL.app's licence (the Rice University
# Software Distribution License, clause 7) does not permit redistribution; see
# assets/ompl_app/README.md. Nothing is downloaded.
#
#   tools/copy_ompl_app_meshes.sh OMPLAPP_DIR
#
# OMPLAPP_DIR is a checkout of https://github.com/ompl/omplapp (the meshes are read from its
# resources/3D/), or a bare git repository of it (read from its HEAD).
set -euo pipefail
cd "$(dirname "$0")/.."
dest=assets/ompl_app
files=(Home_env.dae Abstract_env.dae Twistycool_env.dae bugtrap_env.dae cubicles_env.dae Apartment_env.dae
  spirelli_env.dae)

if [ $# -ne 1 ]; then
  echo "usage: $0 OMPLAPP_DIR   (a local checkout of OMPL.app, e.g. a git clone of" \
       "https://github.com/ompl/omplapp)" >&2
  exit 2
fi
src=$1
if [ ! -d "$src" ]; then
  echo "error: $src is not a folder; pass your local checkout of OMPL.app" >&2
  exit 2
fi

if [ -d "$src/resources/3D" ]; then
  missing=()
  for f in "${files[@]}"; do
    [ -f "$src/resources/3D/$f" ] || missing+=("resources/3D/$f")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "error: $src has no ${missing[*]}; is it a complete checkout of OMPL.app?" >&2
    exit 2
  fi
  for f in "${files[@]}"; do
    cp "$src/resources/3D/$f" "$dest/$f"
    echo "copied $src/resources/3D/$f -> $dest/$f"
  done
elif git --git-dir="$src" rev-parse --verify -q HEAD >/dev/null 2>&1; then
  for f in "${files[@]}"; do
    if ! git --git-dir="$src" cat-file -e "HEAD:resources/3D/$f" 2>/dev/null; then
      echo "error: the git repository $src has no resources/3D/$f at HEAD; is it OMPL.app?" >&2
      exit 2
    fi
  done
  for f in "${files[@]}"; do
    git --git-dir="$src" show "HEAD:resources/3D/$f" > "$dest/$f.tmp"
    mv "$dest/$f.tmp" "$dest/$f"
    echo "copied $src (HEAD) resources/3D/$f -> $dest/$f"
  done
else
  echo "error: $src has no resources/3D/ and is not a git repository of OMPL.app;" \
       "pass the root of your OMPL.app checkout" >&2
  exit 2
fi
echo "now e.g.: build/release/bin/defvol check scenarios/ompl_app/home_door.yaml"
