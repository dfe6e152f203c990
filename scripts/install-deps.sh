#!/usr/bin/env bash
# Installs the Debian packages wheelleg needs, only those that are missing.
# Idempotent; prints nothing when everything is already present.
set -euo pipefail

packages=(
  build-essential cmake
  libnlopt-cxx-dev libceres-dev libeigen3-dev libcli11-dev
  nlohmann-json3-dev libgtest-dev libbenchmark-dev
  libmujoco-dev libqhull-dev  # mujocoConfig.cmake names /usr/include/libqhull_r but does not depend on it
  libdxflib-dev               # DXF outlines (export outline)
  gnuplot-nox                 # report figures (reproduce), SVG terminal
  chromium                    # the report's browser test
  slurm-wlm munge             # sharded design runs: the one-node Slurm test (tests/slurm/run.sh)
  parallel                    # GNU parallel: the same shards on one machine (README)
  clang libclang-rt-14-dev    # make sanitize / make fuzz: clang, ASan/UBSan runtimes, libFuzzer
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

((${#missing[@]} == 0)) && exit 0

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null 2>&1 || { echo "install-deps.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

echo "install-deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
# Install directly when the package lists already know the packages; refresh them first otherwise.
if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null 2>&1; then
  "${sudo_cmd[@]}" apt-get update -q >/dev/null
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
fi
