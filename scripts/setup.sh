#!/usr/bin/env bash
# Installs everything sphdem needs on Debian 12 (run as root or with sudo).
# Idempotent: a second run installs nothing new.
set -euo pipefail
packages=(
  build-essential cmake git pkg-config xz-utils
  libeigen3-dev libtbb-dev doctest-dev libnanoflann-dev libbenchmark-dev
  libtomlplusplus-dev nlohmann-json3-dev
  libthrust-dev libcub-dev
  libvtk9-dev libgdal-dev
  clang libclang-rt-14-dev
  python3 python3-numpy python3-matplotlib
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -q
  $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
echo "sphdem: dependencies installed"
