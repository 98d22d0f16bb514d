#!/usr/bin/env bash
# Runs every CLI end-to-end script in test/cli/ (args: certmesh binary, test data dir,
# project root). Prints one line per script and fails if any script fails.
set -u
bin=${1:?certmesh binary}; data=${2:?test data dir}; root=${3:?project root}
status=0
for script in "$root"/test/cli/*.sh; do
  [ -e "$script" ] || continue
  name=$(basename "$script" .sh)
  out=$(mktemp)
  if bash "$script" "$bin" "$data" "$root" >"$out" 2>&1; then
    echo "ok   $name"
  else
    echo "FAIL $name"; sed 's/^/     /' "$out"; status=1
  fi
  rm -f "$out"
done
exit $status
