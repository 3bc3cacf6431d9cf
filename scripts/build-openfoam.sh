#!/usr/bin/env bash
# Builds the project's OpenFOAM code with wmake against the development kit
# (scripts/openfoam-devkit.sh must have run): the devkit proof library in
# tests/openfoam_devkit/ and, once it exists, openfoam_cases/src/ through its
# Allwmake. Libraries land in $FSCI_BUILD_DIR/openfoam/lib.
#
#   scripts/build-openfoam.sh          build
#   scripts/build-openfoam.sh clean    remove wmake's objects and lnInclude trees
#
# wmake keeps its objects next to the sources (Make/linux64GccDPInt32Opt/) and
# the library's header links in lnInclude/; `clean` removes exactly those.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$FSCI_ROOT/scripts/openfoam-env.sh"

readonly wmake_libraries=("$FSCI_ROOT/tests/openfoam_devkit/fsciUniformAcceleration")
readonly openfoam_cases_src="$FSCI_ROOT/openfoam_cases/src"

clean() {
  local directory
  for directory in "$FSCI_ROOT/tests/openfoam_devkit" "$FSCI_ROOT/openfoam_cases"; do
    [ -d "$directory" ] || continue
    find "$directory" -type d \( -path "*/Make/$WM_OPTIONS" -o -name lnInclude \) \
      -prune -exec rm -rf {} +
  done
  rm -rf "$FSCI_BUILD_DIR/openfoam"
}

build() {
  [ -x "$WM_PROJECT_DIR/platforms/tools/${WM_ARCH}${WM_COMPILER}/wmkdepend" ] ||
    die "the OpenFOAM devkit is missing; run 'make deps' (scripts/openfoam-devkit.sh)"
  mkdir -p "$FOAM_USER_LIBBIN" "$FOAM_USER_APPBIN"
  local start library
  start="$(date +%s)"
  for library in "${wmake_libraries[@]}"; do
    log "wmake libso ${library#"$FSCI_ROOT"/}"
    (cd "$library" && wmake -s libso)
  done
  if [ -f "$openfoam_cases_src/Allwmake" ]; then
    log "openfoam_cases/src/Allwmake"
    (cd "$openfoam_cases_src" && bash ./Allwmake)
  fi
  log "wmake: done in $(seconds_since "$start") s (libraries in $FOAM_USER_LIBBIN)"
}

case "${1:-build}" in
  build) build ;;
  clean) clean ;;
  *) die "usage: $0 [build|clean]" ;;
esac
