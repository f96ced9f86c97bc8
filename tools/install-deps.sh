#!/usr/bin/env bash
# Installs every Debian 12 package defvol builds, tests, benchmarks or renders with.
# Run as root. Idempotent: apt-get skips what is already installed.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: run as root (apt-get needs it), e.g. sudo $0" >&2
  exit 2
fi

packages=(
  # toolchain; Ninja and ccache for every build tree (tools/build_trees.sh)
  build-essential cmake pkg-config clang-format ninja-build ccache
  # numerics and collision
  libeigen3-dev libspectra-dev libbullet-dev
  # planning: OMPL 1.5.2 and the boost dev packages its CMake config requires
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  # meshes and rendering (freetype and DejaVu only to regenerate render/glyph_data.inc,
  # tools/make_glyphs.cpp; the build does not use them)
  libassimp-dev libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
  # input, output, logging; tinygltf writes the .glb of `render --gltf`
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libtinygltf-dev
  # node runs the Khronos glTF validator in the tests (tools/gltf, npm ci below)
  nodejs
  # tests and benchmarks; clang for the libFuzzer targets (tools/fuzz.sh)
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  # the Python module (python/, pybind11) and its tests, for Debian's /usr/bin/python3
  python3-dev pybind11-dev python3-numpy python3-pytest
  # a comma-decimal locale, for the test that output does not depend on the locale
  locales
  # CalculiX, the finite-element reference that `bench fidelity --calculix` reruns (optional at
  # run time; the tests rerun it on a coarse mesh when it is here)
  calculix-ccx
  # ffmpeg turns the frames into animation.mp4 (H.264); its tests probe the result with ffprobe
  ffmpeg
  # Slurm and its authentication daemon: `defvol sweep slurm` submits to them, and the Slurm test
  # (ctest label slurm, tests/slurm/one_node_sweep.sh) starts a one-node cluster of its own
  slurm-wlm munge iproute2
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps.sh: all ${#packages[@]} packages already installed"
else
  echo "install-deps.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
  sed -i 's/^# *\(de_DE.UTF-8 UTF-8\)/\1/' /etc/locale.gen
  grep -q '^de_DE.UTF-8 UTF-8' /etc/locale.gen || echo 'de_DE.UTF-8 UTF-8' >> /etc/locale.gen
  locale-gen > /dev/null
fi

# npm: Debian packages it apart from nodejs (a nodejs from elsewhere may bundle its own).
if ! command -v npm > /dev/null; then
  echo "install-deps.sh: installing npm"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -q --no-install-recommends npm
fi
# The Khronos glTF validator at the version package-lock.json pins (the glTF test runs it).
gltf_tools="$(cd "$(dirname "$0")" && pwd)/gltf"
echo "install-deps.sh: npm ci in $gltf_tools (gltf-validator)"
(cd "$gltf_tools" && npm ci --no-audit --no-fund --loglevel=error)
