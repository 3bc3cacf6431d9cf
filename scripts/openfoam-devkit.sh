#!/usr/bin/env bash
# Builds the OpenFOAM development kit that Debian's openfoam package lacks:
# the headers (as lnInclude trees) and wmake, taken from the very source
# package the installed binaries were built from, in .cache/openfoam/.
# See scripts/openfoam-env.sh for the layout. Nothing is written to /usr; the
# only system change is one deb-src entry so that `apt-get source` works.
#
# Idempotent: a stamp records the source version and the hash of this script,
# so a repeated call returns at once and a changed script rebuilds.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$FSCI_ROOT/scripts/openfoam-env.sh"

readonly cache="$FSCI_OPENFOAM_CACHE"
readonly stamp="$cache/devkit.stamp"
readonly deb_src_file=/etc/apt/sources.list.d/fsci-bookworm-src.sources

# The source version of the installed binaries (1912.200626-1 for the binNMU
# 1912.200626-1+b1), so the headers match the libraries they are used with.
source_version="$(dpkg-query -W -f='${source:Version}' openfoam 2> /dev/null)" ||
  die "the openfoam package is not installed (run scripts/install-apt-packages.sh)"
upstream_version="$(dpkg-query -W -f='${source:Upstream-Version}' openfoam)"
readonly source_version upstream_version
readonly source_tree="$cache/source/openfoam-$upstream_version"

expected_stamp="openfoam $source_version devkit $(sha256sum "${BASH_SOURCE[0]}" | cut -d' ' -f1)"
readonly expected_stamp
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$expected_stamp" ]; then
  log "openfoam devkit: up to date ($source_version)"
  exit 0
fi

start="$(date +%s)"
mkdir -p "$cache"

# The mirror of the existing bookworm entry, so the source comes from where
# the binaries came from (a local mirror or a proxy keeps working).
debian_mirror() {
  local uri=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    uri="$(awk '/^URIs:/ && $2 !~ /security/ { print $2; exit }' \
      /etc/apt/sources.list.d/debian.sources)"
  fi
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri="$(sed -n 's/^deb[[:space:]]\+\(\[[^]]*\][[:space:]]\+\)\?\([^[:space:]]\+\)[[:space:]]\+bookworm[[:space:]].*/\2/p' \
      /etc/apt/sources.list | head -n 1)"
  fi
  echo "${uri:-http://deb.debian.org/debian}"
}

source_is_known() {
  apt-cache showsrc openfoam 2> /dev/null | grep -qx "Version: $source_version"
}

fetch_source() {
  if ! source_is_known; then
    if [ ! -f "$deb_src_file" ]; then
      local mirror
      mirror="$(debian_mirror)"
      log "openfoam devkit: adding deb-src for bookworm main ($mirror) in $deb_src_file"
      printf 'Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main\nSigned-By: %s\n' \
        "$mirror" /usr/share/keyrings/debian-archive-keyring.gpg |
        run_privileged tee "$deb_src_file" > /dev/null
    fi
    run_privileged env DEBIAN_FRONTEND=noninteractive apt-get update -q
    source_is_known ||
      die "apt has no source package openfoam $source_version (see $deb_src_file)"
  fi
  # Unpacked in a scratch folder and moved into place only when complete, so
  # an interrupted download never looks like a source tree.
  local scratch="$cache/source.partial"
  rm -rf "$scratch"
  mkdir -p "$scratch" "$cache/source"
  log "openfoam devkit: apt-get source openfoam=$source_version"
  # As root, apt would download as its sandbox user _apt, who cannot write
  # into the root-owned cache, and fall back to root with a warning.
  (cd "$scratch" && apt-get source -q -o APT::Sandbox::User="$(id -un)" \
    "openfoam=$source_version" > "$cache/apt-get-source.log")
  rm -rf "$source_tree"
  mv "$scratch/openfoam-$upstream_version" "$source_tree"
  rm -rf "$scratch"
}

assemble_project_dir() {
  mkdir -p "$WM_PROJECT_DIR/platforms"
  ln -sfn /usr/share/openfoam/etc "$WM_PROJECT_DIR/etc"
  local part
  for part in src wmake bin META-INFO; do
    ln -sfn "$source_tree/$part" "$WM_PROJECT_DIR/$part"
  done
  # wmake links with -L$WM_PROJECT_DIR/platforms/$WM_OPTIONS/lib: that is
  # where Debian put the libraries.
  mkdir -p "$WM_PROJECT_DIR/platforms/$WM_OPTIONS"
  ln -sfn /usr/lib "$WM_PROJECT_DIR/platforms/$WM_OPTIONS/lib"
}

build_wmake_tools() {
  log "openfoam devkit: building wmake tools (wmkdepend, lemon)"
  "$WM_DIR/src/Allmake" > "$cache/wmake-tools.log" 2>&1 ||
    die "building wmake's tools failed, see $cache/wmake-tools.log"
}

# Every library directory of src/ gets its lnInclude tree (symbolic links to
# the headers and template sources): project code can then include any part of
# OpenFOAM the way upstream code does, -I$(LIB_SRC)/<library>/lnInclude.
build_lninclude_trees() {
  log "openfoam devkit: creating lnInclude trees under src/"
  "$WM_DIR/wmakeLnIncludeAll" -j"$WM_NCOMPPROCS" "$source_tree/src" \
    > "$cache/lninclude.log" 2>&1 ||
    die "wmakeLnIncludeAll failed, see $cache/lninclude.log"
  local required
  for required in OpenFOAM OSspecific/POSIX finiteVolume meshTools fvOptions \
    sampling surfMesh fileFormats dynamicMesh dynamicFvMesh \
    TurbulenceModels/turbulenceModels TurbulenceModels/incompressible \
    transportModels/incompressible; do
    [ -d "$FOAM_SRC/$required/lnInclude" ] ||
      die "no lnInclude tree in src/$required after wmakeLnIncludeAll"
  done
}

rm -f "$stamp"
if [ ! -f "$source_tree/wmake/wmake" ]; then
  fetch_source
fi
assemble_project_dir
build_wmake_tools
build_lninclude_trees
echo "$expected_stamp" > "$stamp"
log "openfoam devkit: ready in $(seconds_since "$start") s ($WM_PROJECT_DIR)"
