#!/usr/bin/env bash
# Installs the Debian packages the testbed needs (../shared/BUILD.md), only those missing.
# Idempotent: a second run installs nothing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  cmake g++ ninja-build pkg-config git clang-format
  libompl-dev libfcl-dev libbullet-dev libeigen3-dev liburdfdom-dev liborocos-kdl-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  graphviz python3-matplotlib python3-numpy
  librsvg2-bin libjs-three chromium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
