# Shared checks of the CLI scripts in test/cli/ (sourced by them, never run on its own:
# cli_tests.sh runs only test/cli/*.sh). Counts passes and failures instead of exiting at
# the first failure, so that one run reports every broken check.
failures=0
passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE PATTERN command...: exit code and a pattern (may be empty) in stdout+stderr
expect() {
  local code=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" != "$code" ]; then fail "exit $rc (want $code): $*"; echo "$out" | tail -20; return; fi
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" <<<"$out"; then
    fail "no '$pattern' in output of: $*"; echo "$out" | tail -20; return
  fi
  pass
}
