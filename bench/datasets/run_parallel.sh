#!/usr/bin/env bash
# bench/datasets/run_parallel.sh — one manifest over several hosts with GNU parallel: the
# manifest is cut into SHARDS shards (`certmesh batch --shard K/SHARDS`), GNU parallel runs
# the shards on the hosts of --sshlogin (':' is this machine), and the shards' summaries are
# merged (`certmesh batch --merge`) into OUT/summary.csv and OUT/summary.json.
#
#   run_parallel.sh [-S LOGINS] [-n SHARDS] [-j JOBS] MANIFEST OUT [mesh options ...]
#
#   -S LOGINS  GNU parallel's --sshlogin list, e.g. ':,4/alice@node1,4/alice@node2' (N/ sets the
#              number of shards run at once on that host; default ':' = this machine only)
#   -n SHARDS  how many shards (default 8; more shards than cores spreads uneven inputs better)
#   -j JOBS    inputs meshed at once inside one shard (certmesh batch -j; default 1)
#
# Every host must see MANIFEST, its inputs and OUT at the same absolute paths (a shared file
# system, or copies synchronised before and fetched back after: bench/README.md), and run
# the certmesh of $CERTMESH (default: this checkout's build/src/cli/certmesh when it exists,
# else `certmesh` from PATH). All shards write into OUT (meshes by name, summaries
# OUT/summary-shard-K-of-SHARDS.*), so a shard that is run again resumes. No scheduler of our
# own: retries, host failures and load balancing are GNU parallel's (--retries, --joblog).
# Exit: that of the merge (0 every input meshed, 1 some failed or missing, 2 bad input).
set -euo pipefail

logins=':'
shards=8
jobs=1
while getopts 'S:n:j:' opt; do
  case $opt in
    S) logins=$OPTARG ;;
    n) shards=$OPTARG ;;
    j) jobs=$OPTARG ;;
    *) echo "usage: run_parallel.sh [-S LOGINS] [-n SHARDS] [-j JOBS] MANIFEST OUT [mesh options ...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || { echo "usage: run_parallel.sh [-S LOGINS] [-n SHARDS] [-j JOBS] MANIFEST OUT [mesh options ...]" >&2; exit 2; }
manifest=$(realpath "$1"); out=$(realpath -m "$2"); shift 2
here=$(cd "$(dirname "$0")/../.." && pwd)
if [ -z "${CERTMESH:-}" ]; then
  if [ -x "$here/build/src/cli/certmesh" ]; then CERTMESH=$here/build/src/cli/certmesh; else CERTMESH=certmesh; fi
fi
command -v parallel > /dev/null || { echo "run_parallel.sh: GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }

# shard K: exit 1 (some input failed) is a result, not a failure of the job; 2 and more are
mkdir -p "$out"
seq 1 "$shards" | parallel --sshlogin "$logins" --joblog "$out/parallel.joblog" \
  "$CERTMESH batch $(printf '%q' "$manifest") -o $(printf '%q' "$out") --shard {}/$shards -j $jobs --quiet $(printf '%q ' "$@") || [ \$? -eq 1 ]"
"$CERTMESH" batch --merge "$out" -o "$out"
