# Shared by the shell tests (sourced): a scratch folder removed on exit, failure bookkeeping,
# reading a JSON field, and interrupting a command.
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "FAIL $*"; fail=1; }
json() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))$2)" "$1"; }
# interrupt_after SECONDS SIGNAL LOG command...: runs the command in the background with
# stdout discarded and stderr into LOG, sends SIGNAL SECONDS after its first progress line
# (so a loaded machine that is slow to start it does not signal it before it runs; at most
# 120 s of waiting) and sets rc to its exit code.
interrupt_after() {
  local seconds=$1 signal=$2 log=$3
  shift 3
  "$@" >/dev/null 2>"$log" &
  local pid=$!
  for _ in $(seq 1200); do
    grep -q '^\[' "$log" 2>/dev/null && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
  done
  sleep "$seconds"
  kill -"$signal" $pid
  wait $pid
  rc=$?
}
