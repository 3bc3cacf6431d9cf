# Shared helpers for the set-up scripts (sourced, not executed).
#
# Every set-up step must work both as root (containers, CI) and as a normal
# user with sudo (a workstation), so privileged commands go through
# run_privileged instead of calling sudo unconditionally.

FSCI_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export FSCI_ROOT

log() {
  printf '[fsci %s] %s\n' "$(date -u +%H:%M:%S)" "$*" >&2
}

die() {
  printf '[fsci] error: %s\n' "$*" >&2
  exit 1
}

run_privileged() {
  if [ "$(id -u)" -eq 0 ]; then
    "$@"
  elif command -v sudo > /dev/null 2>&1; then
    sudo "$@"
  else
    die "'$*' needs root and sudo is not installed; run it as root once"
  fi
}

# Prints the elapsed seconds since the value given (from `date +%s`), so each
# step can report its own cost in the log that CI keeps.
seconds_since() {
  echo $(( $(date +%s) - $1 ))
}
