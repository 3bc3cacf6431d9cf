# OpenFOAM environment for fsci: source it (bash) before `wmake` or before
# running Debian's OpenFOAM solvers with the project's libraries.
#
#   source scripts/openfoam-env.sh
#
# Debian's openfoam package (v1912) ships binaries and libraries in /usr/bin
# and /usr/lib and its configuration in /usr/share/openfoam/etc, but neither
# headers nor wmake. scripts/openfoam-devkit.sh fetches the matching source
# package into .cache/openfoam/ and assembles one project directory from the
# two halves:
#
#   .cache/openfoam/OpenFOAM-v1912/
#     etc     -> /usr/share/openfoam/etc   (what Debian's solvers read)
#     src     -> source/.../src            (headers, lnInclude trees)
#     wmake   -> source/.../wmake          (make rules and scripts)
#     bin     -> source/.../bin            (foamEtcFile, used by wmake)
#     META-INFO -> source/.../META-INFO    (the API version foamEtcFile reports)
#     platforms/tools/linux64Gcc/          (wmkdepend, lemon, built here)
#
# wmake derives both the header root (LIB_SRC) and its tools from
# WM_PROJECT_DIR, and the solvers derive their etc/ from it, so one directory
# that holds all of them lets the same environment build and run.
#
# The project's own OpenFOAM libraries and applications go to
# $FSCI_BUILD_DIR/openfoam/{lib,bin} (FSCI_BUILD_DIR defaults to build/ in the
# repository), never to /usr. Safe to source under `set -u`; sourcing twice
# does not grow PATH or LD_LIBRARY_PATH.

FSCI_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export FSCI_ROOT

FSCI_BUILD_DIR="${FSCI_BUILD_DIR:-build}"
case "$FSCI_BUILD_DIR" in
  /*) ;;
  *) FSCI_BUILD_DIR="$FSCI_ROOT/$FSCI_BUILD_DIR" ;;
esac
export FSCI_BUILD_DIR

export FSCI_OPENFOAM_CACHE="$FSCI_ROOT/.cache/openfoam"

# Build configuration of Debian's binaries (debian/rules of openfoam
# 1912.200626-1): double precision, 32-bit labels, system Open MPI. A library
# compiled with any other label size or precision loads but corrupts memory.
export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
export WM_PROJECT_DIR="$FSCI_OPENFOAM_CACHE/OpenFOAM-v1912"
export WM_DIR="$WM_PROJECT_DIR/wmake"
export WM_OSTYPE=POSIX
export WM_ARCH=linux64
export WM_COMPILER=Gcc
export WM_COMPILER_TYPE=system
export WM_COMPILER_LIB_ARCH=64
export WM_PRECISION_OPTION=DP
export WM_LABEL_SIZE=32
export WM_LABEL_OPTION=Int32
export WM_COMPILE_OPTION=Opt
export WM_MPLIB=SYSTEMOPENMPI
export WM_OPTIONS=linux64GccDPInt32Opt
# The machine is shared by parallel builds; wmake -j uses this.
export WM_NCOMPPROCS="${WM_NCOMPPROCS:-2}"

export FOAM_SRC="$WM_PROJECT_DIR/src"
export FOAM_ETC="$WM_PROJECT_DIR/etc"
export FOAM_APPBIN=/usr/bin
export FOAM_LIBBIN=/usr/lib
export FOAM_EXT_LIBBIN=/usr/lib
export FOAM_MPI=openmpi-system
export MPI_ARCH_PATH=/usr/lib/x86_64-linux-gnu/openmpi
export FOAM_USER_LIBBIN="$FSCI_BUILD_DIR/openfoam/lib"
export FOAM_USER_APPBIN="$FSCI_BUILD_DIR/openfoam/bin"
export WM_PROJECT_USER_DIR="$FSCI_BUILD_DIR/openfoam"

# Prepends a directory to a colon-separated variable unless it is already there.
fsci_prepend_path() {
  local variable="$1" directory="$2" current
  current="${!variable:-}"
  case ":$current:" in
    *":$directory:"*) ;;
    *) export "$variable=$directory${current:+:$current}" ;;
  esac
}

# Appended, not prepended: Debian's /usr/bin versions of OpenFOAM's helper
# scripts must win over the source tree's.
case ":$PATH:" in
  *":$WM_PROJECT_DIR/bin:"*) ;;
  *) export PATH="$PATH:$WM_PROJECT_DIR/bin" ;;
esac
fsci_prepend_path PATH "$WM_DIR"
fsci_prepend_path PATH "$FOAM_USER_APPBIN"
fsci_prepend_path LD_LIBRARY_PATH "$FOAM_USER_LIBBIN"
unset -f fsci_prepend_path
