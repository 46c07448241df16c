#!/usr/bin/env bash
# Installs the Debian packages hernav builds and runs with (or, given names, those packages:
# scripts/fuzz.sh asks for clang). Does nothing when all are present. Python 3 is among them:
# make demo's plan (scripts/demo_plan.py) and make test's virtual environment need it, and a
# bare Debian has none. Open MPI comes only for a build with data-parallel training
# (CMAKE_FLAGS holding -DHERNAV_MPI=ON, as make passes it): 31 packages, gfortran among them, that
# the default build never uses.
set -euo pipefail
packages=("$@")
[ ${#packages[@]} -gt 0 ] || packages=(
  build-essential cmake ninja-build pkg-config ccache
  libeigen3-dev libbullet-dev libassimp-dev libyaml-cpp-dev libcli11-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libegl-dev libopengl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libgtest-dev zlib1g-dev libdnnl-dev
  python3 python3-venv python3-dev
)
if [ $# -eq 0 ]; then
  case " ${CMAKE_FLAGS:-} " in *HERNAV_MPI=ON*) packages+=(libopenmpi-dev openmpi-bin) ;; esac
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
