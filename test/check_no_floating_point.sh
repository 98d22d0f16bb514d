#!/usr/bin/env bash
# Fails if the words float or double (so also long double) appear anywhere in src/ or
# include/, comments included: certmesh computes exactly, and the rule is kept simple.
set -u
root=${1:?project root}
hits=$(grep -rnwE 'float|double' "$root/src" "$root/include" || true)
if [ -n "$hits" ]; then
  echo "floating point types found in src/ or include/ (forbidden, see DESIGN.md):"
  echo "$hits"
  exit 1
fi
echo "no floating point in src/ and include/"
