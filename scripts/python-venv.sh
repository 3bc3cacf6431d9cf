#!/usr/bin/env bash
# Creates the isolated Python environment .venv/ with the pinned packages of
# requirements.txt. Not built on Debian's python3 packages
# (no --system-site-packages), so Debian's Snakemake 7 or numpy can never
# shadow the tested versions.
#
# Idempotent: a stamp inside the venv records the interpreter and the hash of
# requirements.txt; a repeated call with both unchanged returns at once, and a
# change of either rebuilds the venv from scratch.
#
# PYTHON selects the interpreter (default python3: Debian's 3.11 on a fresh
# machine, or whatever python3 is first on PATH).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

readonly python="${PYTHON:-python3}"
readonly venv="$FSCI_ROOT/.venv"
readonly requirements="$FSCI_ROOT/requirements.txt"
readonly stamp="$venv/fsci-requirements.stamp"

command -v "$python" > /dev/null || die "no Python interpreter '$python' on PATH"
python_version="$("$python" -c 'import sys; print("%d.%d.%d" % sys.version_info[:3])')"
"$python" -c 'import sys; sys.exit(sys.version_info < (3, 11))' ||
  die "Python >= 3.11 is required (Snakemake 9, numpy 2.4), '$python' is $python_version"

expected_stamp="python $python_version requirements $(sha256sum "$requirements" | cut -d' ' -f1)"
readonly expected_stamp
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$expected_stamp" ] &&
  "$venv/bin/python" -c '' 2> /dev/null; then
  log "python: .venv up to date (Python $python_version)"
  exit 0
fi

start="$(date +%s)"
# Made anew rather than patched: pip would keep packages that requirements.txt
# no longer lists, and the venv would drift from what a fresh machine gets.
log "python: creating .venv with $python ($python_version)"
rm -rf "$venv"
"$python" -m venv "$venv" ||
  die "'$python -m venv' failed; on Debian it needs the python3-venv package"
log "python: installing requirements.txt into .venv"
"$venv/bin/python" -m pip install --no-input --disable-pip-version-check -q \
  -r "$requirements"
echo "$expected_stamp" > "$stamp"
log "python: ready in $(seconds_since "$start") s"
