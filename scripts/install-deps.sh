#!/usr/bin/env bash
# Installs, with apt-get, exactly the Debian packages hatch needs that are missing.
# Safe to run again: prints what it found and what it installed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libnanoflann-dev libosd-dev
  libcairo2-dev libcli11-dev libfast-float-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev
  parallel librsvg2-bin poppler-utils libxml2-utils
  libpugixml-dev
)

missing=()
for p in "${packages[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    :
  else
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${#missing[@]} package(s)"
