#!/usr/bin/env bash
# Everything fsci needs that is not in the repository: Debian packages, the
# OpenFOAM development kit (.cache/openfoam/) and the Python venv (.venv/).
# Each step checks first and returns in a moment when nothing is missing.
#
# Serialised with a lock, because `make test` and `make run` started at the
# same time in one work tree would otherwise both unpack the same cache.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mkdir -p "$FSCI_ROOT/.cache"
exec 9> "$FSCI_ROOT/.cache/deps.lock"
flock 9

start="$(date +%s)"
bash "$FSCI_ROOT/scripts/install-apt-packages.sh"
bash "$FSCI_ROOT/scripts/openfoam-devkit.sh"
bash "$FSCI_ROOT/scripts/python-venv.sh"
log "deps: all present ($(seconds_since "$start") s)"
