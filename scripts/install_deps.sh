#!/usr/bin/env bash
# Installs every build and test dependency from Debian's archive (Debian 12 "bookworm").
# Idempotent: packages already present are left alone; `apt-get update` runs once, only
# when something is missing.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libbullet-dev          # Bullet 3.24; we link the double-precision build (bullet-float64)
  libeigen3-dev libopencv-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  googletest libgtest-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy   # render/ plot scripts use Debian's python3
  python3-yaml           # plot scripts read a run's config.yaml
  python3-vtk9           # tests read our VTK files back with VTK's own reader
  parallel               # GNU parallel: runs a campaign's jobs.txt (tests/test_campaign.sh)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
