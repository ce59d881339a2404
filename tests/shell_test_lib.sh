# Shared by the shell tests (sourced): a scratch folder removed on exit, failure bookkeeping,
# reading a JSON field, and interrupting a command.
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "FAIL $*"; fail=1; }
json() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))$2)" "$1"; }
# interrupt_after SECONDS SIGNAL LOG command...: runs the command in the background with
# stdout discarded and stderr into LOG, sends SIGNAL after SECONDS and sets rc to its exit code.
interrupt_after() {
  local seconds=$1 signal=$2 log=$3
  shift 3
  "$@" >/dev/null 2>"$log" &
  local pid=$!
  sleep "$seconds"
  kill -"$signal" $pid
  wait $pid
  rc=$?
}
