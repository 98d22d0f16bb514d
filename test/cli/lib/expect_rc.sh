# Fail-fast checks of the CLI scripts in test/cli/ that stop at their first failure (sourced,
# never run on its own). The sourcing script sets $tmp (a scratch folder) first.
fail() { echo "$(basename "$0"): FAIL: $*" >&2; exit 1; }

# expect_rc CODE DESCRIPTION command...: stdout to $tmp/out, stderr to $tmp/err
expect_rc() {
  local want=$1 what=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq "$want" ] || { cat "$tmp/out" "$tmp/err" >&2; fail "$what: exit $rc, expected $want"; }
}
