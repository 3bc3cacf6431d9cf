#!/usr/bin/env bash
# Installs the Debian 12 packages fsci builds and runs against, but only the
# ones that are missing: dpkg-query answers in well under a second, so a
# second `make deps` does not touch the network.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

readonly packages=(
  # Toolchain and build tools
  build-essential cmake pkg-config dpkg-dev flex bison m4
  # Fluid: Debian's OpenFOAM v1912 binaries and libraries (headers come from
  # its source package, see openfoam-devkit.sh)
  openfoam libopenfoam
  # Solid: deal.II 9.4 and the PETSc it was built with
  libdeal.ii-dev petsc-dev
  # transfer_lib: CGAL's broad phase and predicates need GMP and MPFR
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libtbb-dev libboost-dev
  # Meshing: the pipeline calls the gmsh wheel of the venv, whose libgmsh
  # links these X11/OpenGL libraries even when it never opens a window; the
  # Debian binary is kept for interactive use
  gmsh libglu1-mesa libgl1 libx11-6 libxext6 libxrender1 libxcursor1
  libxfixes3 libxft2 libxinerama1 libfontconfig1 libgomp1
  # MPI and parallel HDF5 for the coupled runs and the field output
  libopenmpi-dev openmpi-bin libhdf5-openmpi-dev zlib1g-dev
  # Unit tests
  googletest libgtest-dev
  # The isolated Python environment (Debian's python3 lacks ensurepip)
  python3 python3-venv
)

missing=()
for package in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${db:Status-Status}' "$package" 2> /dev/null || true)"
  if [ "$status" != "installed" ]; then
    missing+=("$package")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  log "apt: all ${#packages[@]} packages present"
  exit 0
fi

start="$(date +%s)"
log "apt: installing ${#missing[@]} missing packages: ${missing[*]}"
run_privileged env DEBIAN_FRONTEND=noninteractive apt-get update -q
run_privileged env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -q --no-install-recommends "${missing[@]}"
log "apt: done in $(seconds_since "$start") s"
