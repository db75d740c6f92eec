#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian package that the build, the tests, the benches and the figures need.
# Idempotent: installs only what is missing. Runs apt-get directly as root, through sudo otherwise.
set -euo pipefail
packages=(
  build-essential cmake g++ git
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  python3-matplotlib python3-numpy
  parallel slurm-wlm munge time  # landloc sweep engines (scripts/sweep_parallel.sh, sweep_slurm.sbatch) and their tests; bench/sweep_speedup.sh
  clang libclang-rt-14-dev  # scripts/fuzz.sh: clang++ and the libFuzzer runtime (libclang_rt.fuzzer)
  nodejs chromium  # `landloc view`: three.js bundled at build time (npm); its test drives headless Chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm comes with some nodejs builds (NodeSource's) and as Debian's own package with Debian's nodejs.
command -v npm >/dev/null 2>&1 || dpkg-query -W -f='${Status}' npm 2>/dev/null | grep -q "install ok installed" || missing+=(npm)
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
echo "setup: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
