#!/usr/bin/env bash
# Installs what the suite needs on Debian 12 (run as root). Skips apt when all
# packages are already present, so repeated runs are fast.
# openmpi-bin provides mpirun (/usr/bin/mpirun -> orterun) for the MPI tests
# (Testing/Python/test_mpi.py: mpirun -np 2 pvbatch --mpi).
set -euo pipefail
packages=(paraview paraview-dev python3-paraview libglew-dev libosmesa6-dev xvfb xauth
  libopenmpi-dev openmpi-bin python3-pytest python3-numpy python3-matplotlib cmake ninja-build g++ make)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
