#!/usr/bin/env bash
# Hostile input for `certmesh mesh` and `certmesh verify` (args: certmesh binary, test data dir,
# project root). The users' rule: bad input gets a clear error naming the file and, where it
# applies, the curve (index / curve_id) or line; a documented exit code (README: 2 bad input or
# usage, 3 a limit, 1 a failed check of verify); never exit 4 or a signal; no output file at all.
# The corpus is test/data/hostile/ (written by make_hostile.py); huge inputs are made here.
# Prints `ok   name` / `FAIL name` per case, runs every case, exits 1 if any failed.
set -u
bin=$1; data=$2; root=$3
hd=$data/hostile
disc=$data/domains/disc4.json
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
outdir=$tmp/out
out=$outdir/o.json
failed=0; passed=0
limit=30  # seconds per case; every case here takes well under a second in a release build

report_fail() {  # name, why, command...
  local name=$1 why=$2; shift 2
  echo "FAIL $name: $why"
  echo "     command: $*"
  sed -n '1,4s/^/     stderr: /p' "$tmp/stderr"
  failed=$((failed + 1))
}

# expect NAME CODES PATTERN... -- ARGS...
#   CODES: the accepted exit code(s), e.g. 2 or 2/3. Each PATTERN must occur in stderr (fixed
#   string). The output directory must stay empty (no output and no temporary file left), and a
#   refusal (2 or 3) prints nothing on stdout.
expect() {
  local name=$1 codes=$2; shift 2
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  rm -rf "$outdir"; mkdir -p "$outdir"
  timeout "${case_limit:-$limit}" "$bin" "$@" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
  local rc=$?
  if [ $rc -eq 124 ]; then report_fail "$name" "timed out after ${case_limit:-$limit} s" "$@"; return; fi
  if [ $rc -gt 128 ]; then report_fail "$name" "killed by signal $((rc - 128))" "$@"; return; fi
  if [ $rc -eq 4 ]; then report_fail "$name" "internal error (exit 4), expected $codes" "$@"; return; fi
  case "/$codes/" in
    */$rc/*) ;;
    *) report_fail "$name" "exit $rc, expected $codes" "$@"; return ;;
  esac
  local p
  for p in "${patterns[@]}"; do
    grep -qF -- "$p" "$tmp/stderr" || { report_fail "$name" "stderr does not name '$p'" "$@"; return; }
  done
  # a reached limit (exit 3) leaves exactly the failure dump beside the first output: the
  # input, re-runnable, and a picture (src/cli/failure_dump.hpp); never the output itself
  if [ $rc -eq 3 ] && [ -e "$outdir/o.failure.json" ]; then
    "$bin" mesh "$outdir/o.failure.json" -o "$tmp/rerun.json" --quiet --max-elements 1 >/dev/null 2>&1
    [ $? -eq 3 ] || { report_fail "$name" "failure dump o.failure.json does not re-run" "$@"; return; }
    grep -q "<svg" "$outdir/o.failure.svg" || { report_fail "$name" "no failure picture" "$@"; return; }
    rm -f "$outdir/o.failure.json" "$outdir/o.failure.svg"
  fi
  if [ -n "$(ls -A "$outdir")" ]; then
    report_fail "$name" "left output behind: $(ls -A "$outdir" | tr '\n' ' ')" "$@"; return
  fi
  if [ $rc -ne 1 ] && [ -s "$tmp/stdout" ]; then
    report_fail "$name" "refusal printed on stdout: $(head -c 80 "$tmp/stdout")" "$@"; return
  fi
  echo "ok   $name"; passed=$((passed + 1))
}

# mesh_bad NAME FILE CODE PATTERN... [-- EXTRA ARGS]: mesh FILE (in $hd unless absolute), expect
# CODE, stderr names the file's base name and every PATTERN.
mesh_bad() {
  local name=$1 file=$2 code=$3; shift 3
  case "$file" in */*) ;; *) file=$hd/$file ;; esac
  local patterns=() extra=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  [ $# -gt 0 ] && { shift; extra=("$@"); }
  expect "$name" "$code" "$(basename "$file")" "${patterns[@]}" -- mesh "$file" -o "$out" --quiet "${extra[@]}"
}

# mesh_opt NAME CODE PATTERN... -- OPTIONS: mesh disc4.json with bad OPTIONS; stderr names the
# option (the input file is fine, so it need not be named).
mesh_opt() {
  local name=$1 code=$2; shift 2
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  expect "$name" "$code" "${patterns[@]}" -- mesh "$disc" -o "$out" --quiet "$@"
}

# mesh_good NAME FILE [EXTRA ARGS]: legal (if odd) input meshes (exit 0) and verifies.
mesh_good() {
  local name=$1 file=$hd/$2; shift 2
  rm -rf "$outdir"; mkdir -p "$outdir"
  timeout "$limit" "$bin" mesh "$file" -o "$out" --quiet "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  if [ $rc -ne 0 ]; then report_fail "$name" "exit $rc, expected 0 (a legal domain)" mesh "$file" -o "$out" --quiet "$@"; return; fi
  timeout "$limit" "$bin" verify "$out" --curves "$file" >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  if [ $rc -ne 0 ]; then report_fail "$name" "its mesh does not verify (exit $rc)" verify "$out" --curves "$file"; return; fi
  echo "ok   $name"; passed=$((passed + 1))
}

# ---------------------------------------------------------------- mesh: JSON syntax
mesh_bad empty            empty.json 2 "empty.json:1:1"
mesh_bad whitespace       whitespace.json 2 "whitespace.json:3"
mesh_bad empty-array      empty_array.json 2 "empty"
mesh_bad not-json         not_json.json 2 "not_json.json:1:1"
mesh_bad truncated        truncated.json 2 "truncated.json:2:"
mesh_bad trailing-garbage trailing_garbage.json 2 "trailing_garbage.json:2:1"
mesh_bad two-documents    two_documents.json 2 "two_documents.json:2:1"
mesh_bad unterminated-str unterminated_string.json 2 "unterminated_string.json:1:"
mesh_bad duplicate-key    duplicate_key.json 2 "duplicate_key.json:1:" '"type"'
mesh_bad top-level-object top_level_object.json 2 "top_level_object.json:1:1"
mesh_bad nul-byte         nul_byte.json 2 "nul_byte.json:1:"
mesh_bad bad-escape       bad_escape.json 2 "bad_escape.json:1:"
head -c 100000 /dev/zero | tr '\0' '[' > "$tmp/deep_arrays.json"
mesh_bad deep-arrays      "$tmp/deep_arrays.json" 2 "deep_arrays.json:1:" "nesting"
{ printf '['; for _ in $(seq 2000); do printf '{"a": '; done; } > "$tmp/deep_objects.json"
mesh_bad deep-objects     "$tmp/deep_objects.json" 2 "deep_objects.json:1:" "nesting"

# ---------------------------------------------------------------- mesh: wrong types
mesh_bad string-coordinate string_coordinate.json 2 "string_coordinate.json:1:" "curve 0" "abc"
mesh_bad fraction-by-zero  fraction_by_zero.json 2 "fraction_by_zero.json:1:" "curve 0" "1/0"
mesh_bad null-coordinate   null_coordinate.json 2 "null_coordinate.json:1:" "curve 0" "null"
mesh_bad bool-coordinate   bool_coordinate.json 2 "bool_coordinate.json:1:" "curve 0"
mesh_bad object-point      object_point.json 2 "object_point.json:1:" "curve 0" "object"
mesh_bad three-coordinates three_coordinates.json 2 "three_coordinates.json:1:" "curve 0"
mesh_bad poles-not-points  poles_not_points.json 2 "poles_not_points.json:1:" "curve 0" "pole 0"
mesh_bad poles-object      poles_object.json 2 "poles_object.json:1:" "curve 0" "poles"
mesh_bad curve-is-array    curve_is_array.json 2 "curve_is_array.json:1:" "curve 0"
mesh_bad type-number       type_number.json 2 "type_number.json:1:" "curve 0" "type"

# ---------------------------------------------------------------- mesh: numbers
{ printf '[{"type": "Line", "start": [0, 0], "end": [1%s, 0]}]' "$(head -c 50000 /dev/zero | tr '\0' '7')"; } > "$tmp/digits_50000.json"
mesh_bad nan               nan.json 2 "nan.json:1:" "NaN"
mesh_bad infinity          infinity.json 2 "infinity.json:1:" "Infinity"
# numbers beyond the bit limit of exact input (exact/decimal.hpp, --max-bits) are a limit
mesh_bad exponent-huge     exp_huge.json 3 "exp_huge.json:1:" "curve_id 0" "exponent" "--max-bits"
mesh_bad exponent-tiny     exp_tiny.json 3 "exp_tiny.json:1:" "curve_id 0" "exponent" "--max-bits"
mesh_bad exponent-overflow exp_overflow.json 3 "exp_overflow.json:1:" "curve_id 0" "exponent" "--max-bits"
# a square of side 1e-10000 is legal JSON; refused at once instead of running for minutes
case_limit=5 mesh_bad tiny-square-1e-10000 tiny_square.json 3 "tiny_square.json:1:" "1e-10000" "--max-bits"
mesh_bad digits-50000      "$tmp/digits_50000.json" 3 "digits_50000.json:1:" "characters" "--max-bits"
mesh_good binary64-range   binary64_range.json
mesh_bad hex-number        hex_number.json 2 "hex_number.json:1:"
mesh_bad leading-plus      leading_plus.json 2 "leading_plus.json:1:"
mesh_good big-integer-500-digits big_integer.json
mesh_good negative-zero    neg_zero.json

# ---------------------------------------------------------------- mesh: structure
mesh_bad missing-end       missing_end.json 2 "missing_end.json:1:" "curve_id 4" '"end"'
mesh_bad missing-poles     missing_poles.json 2 "missing_poles.json:1:" "curve_id 4" '"poles"'
mesh_bad missing-type      missing_type.json 2 "missing_type.json:1:" "curve_id 4" '"type"'
mesh_bad unknown-type      unknown_type.json 2 "unknown_type.json:1:" "curve_id 4" "Arc"
mesh_bad degree-mismatch   degree_mismatch.json 2 "degree_mismatch.json:1:" "curve_id 4" "degree"
mesh_bad degree-fraction   degree_fraction.json 2 "degree_fraction.json:1:" "curve_id 4" "degree"
mesh_bad degree-negative   degree_negative.json 2 "degree_negative.json:1:" "curve_id 4" "degree"
mesh_bad one-pole          one_pole.json 2 "one_pole.json:1:" "curve_id 4"
mesh_bad zero-length-line  zero_length_line.json 2 "zero_length_line.json:3:" "curve 2" "curve_id 4"
mesh_bad all-poles-equal   all_poles_equal.json 2 "all_poles_equal.json:1:" "curve_id 4"
mesh_bad curve-id-fraction curve_id_fraction.json 2 "curve_id_fraction.json:1:" "curve 0" "curve_id"
mesh_bad curve-id-string   curve_id_string.json 2 "curve_id_string.json:1:" "curve 0" "curve_id"
mesh_bad curve-id-huge     curve_id_huge.json 2 "curve_id_huge.json:1:" "curve 0" "curve_id"
# curve_id names a curve in messages: two curves with the same name are ambiguous
mesh_bad duplicate-curve-ids duplicate_curve_ids.json 2 "curve 0" "curve 1" "curve_id 7"

# ---------------------------------------------------------------- mesh: geometry (Sec. 3.1)
# an exact duplicate (a side listed twice) is merged, both input curves covered (verify)
mesh_good duplicate-curves  duplicate_curves.json
mesh_bad overlap-subarc    overlap_subarc.json 2 "curve_id 20" "curve_id 21" "same tangent" "partly coincident"
# overlapping collinear Lines are cut at each other's ends and the common part merged
mesh_good overlap-lines     overlap_lines.json
mesh_bad curved-crossing   curved_crossing.json 2 "curve_id 30" "curve_id 31"
# a rounding overshoot: both curves, the crossing and how far it is from the nearest end
mesh_bad micro-crossing    micro_crossing.json 2 "curve_id 110" "curve_id 112" "at about (0.0049" "0.005 from the start of curve 0"
# layers 1e-6 apart: the closed domain meshes (the gap is exterior); the padded box is refused
# by name, not bisected towards millions of pieces
mesh_good gap-layers       gap_layers.json
mesh_bad gap-layers-box    gap_layers.json 2 "curve_id 1" "curve_id 4" "come within about 1.0" "2^-20" -- --box
mesh_bad t-contact         t_contact.json 2 "curve_id 40" "curve_id 41"
mesh_bad loop-cubic        loop_cubic.json 2 "curve_id 50"
mesh_bad cusp-cubic        cusp_cubic.json 2 "curve_id 60"
mesh_bad irregular-end     irregular_end.json 2 "curve_id 62"
# out and back (poles symmetric): c'(1/2) = 0. A closed one is split at t = 1/2 before the
# joints are ordered; it must be refused as not regular, never reach the bending order
mesh_bad out-back-quadratic out_back_quadratic.json 2 "curve_id 100" "not regular" "t = 0.5"
mesh_bad out-back-quadratic-diagonal out_back_quadratic_diagonal.json 2 "curve_id 101" "not regular" "t = 0.5"
mesh_bad out-back-cubic    out_back_cubic.json 2 "curve_id 103" "not regular" "t = 0.5"
mesh_bad out-back-quartic  out_back_quartic.json 2 "curve_id 104" "not regular" "t = 0.5"
mesh_bad out-back-quintic  out_back_quintic.json 2 "curve_id 105" "not regular" "t = 0.5"
mesh_bad out-back-open     out_back_open.json 2 "curve_id 106" "not regular"
mesh_bad crescent-zero-angle crescent.json 2 "curve_id 70" "curve_id 71"
mesh_bad open-chain-no-box open_chain.json 2 "closed" -- --no-box
mesh_bad missing-input     "$tmp/no_such_file.json" 2
mesh_bad input-is-dir      "$tmp" 2
# a teardrop: one cubic closing on itself with a 90-degree corner, a legal domain
mesh_good closed-single-curve closed_single.json

# ---------------------------------------------------------------- mesh: options and outputs
mesh_opt mu-below-mu-phi 2 "mu_phi" -- --mu 3
mesh_opt mu-not-a-number 2 "--mu" "abc" -- --mu abc
mesh_opt mu-zero-denominator 2 "--mu" -- --mu 1/0
mesh_opt rho-one 2 "rho" -- --rho 1
mesh_opt rho-negative 2 "rho" -- --rho -1
mesh_opt order-below-degree 2 "curve_id 0" "order" -- --order 1
mesh_opt order-zero 2 "--order" -- --order 0
mesh_opt order-huge 2 "--order" -- --order 99999999999999999999
mesh_opt tan-phi-zero 2 "tan(phi)" -- --tan-phi 0
mesh_opt tan-phi-negative 2 "tan(phi)" -- --tan-phi -1
mesh_opt max-elements-1 3 "limit" -- --max-elements 1
mesh_opt max-bisections-1 3 "limit" -- --max-bisections 1
mesh_opt threads-0 2 "--threads" -- --threads 0
mesh_opt threads-fraction 2 "--threads" -- --threads 1.5
mesh_opt threads-word 2 "--threads" -- --threads many
expect verify-threads-0 2 "--threads" -- verify "$disc" --threads 0
# a margin of 5 element lengths cannot hold between neighbours along one curve: refuse the
# option (2) or stop at a limit (3), promptly
case_limit=10 mesh_opt lambda-5 2/3 "lambda" -- --lambda 5
mesh_opt unknown-option 2 "--frobnicate" -- --frobnicate
mesh_opt msh-version-3 2 "--msh-version" -- --msh-version 3
mesh_opt box-and-no-box 2 "--box" -- --box --no-box
expect missing-o-value 2 "-o" -- mesh "$disc" -o
expect no-output 2 "-o" -- mesh "$disc"
expect two-inputs 2 "one input" -- mesh "$disc" "$disc" -o "$out"
expect unknown-extension 2 "o.txt" -- mesh "$disc" -o "$outdir/o.txt"
expect output-dir-missing 2 "$tmp/none/o.json" -- mesh "$disc" -o "$tmp/none/o.json" --quiet
mkdir -p "$tmp/isdir.json"
expect output-is-dir 2 "isdir.json" -- mesh "$disc" -o "$tmp/isdir.json" --quiet
expect stdout-refusal 2 "crescent.json" -- mesh "$hd/crescent.json" -o - --quiet
# all or nothing: when one output cannot be written, none is left behind
expect second-output-fails 2 "$tmp/none/o.msh" -- mesh "$disc" -o "$out" -o "$tmp/none/o.msh" --quiet
expect stats-output-fails 2 "$tmp/none/s.json" -- mesh "$disc" -o "$out" --stats "$tmp/none/s.json" --quiet

# special output paths (io/atomic_file.hpp): devices, fifos and directories are refused, also
# behind a symbolic link, and never replaced by a regular file; a link is written through
mkfifo "$tmp/pipe.json"
expect output-fifo 2 "pipe.json" "fifo" -- mesh "$disc" -o "$tmp/pipe.json" --quiet
[ -p "$tmp/pipe.json" ] || report_fail output-fifo-kept "the fifo was replaced" mesh
ln -s /dev/null "$tmp/null.json"
expect output-link-to-dev-null 2 "null.json" "/dev/null" -- mesh "$disc" -o "$tmp/null.json" --quiet
[ -c /dev/null ] && [ -L "$tmp/null.json" ] || report_fail output-dev-null-kept "/dev/null or the link replaced" mesh
expect output-name-256 2 "too long" -- mesh "$disc" -o "$outdir/$(head -c 251 /dev/zero | tr '\0' n).json" --quiet
symlink_through() {  # the link stays a link, its target gets the mesh; names of 255 bytes work
  local name=output-symlink-written-through long
  rm -rf "$outdir"; mkdir -p "$outdir/real"
  echo old > "$outdir/real/m.json"; ln -s real/m.json "$outdir/link.json"
  long=$outdir/$(head -c 250 /dev/zero | tr '\0' n).json
  if ! "$bin" mesh "$disc" -o "$outdir/link.json" -o "$long" --quiet >"$tmp/stdout" 2>"$tmp/stderr"; then
    report_fail $name "exit $?" mesh "$disc" -o "$outdir/link.json"; return
  fi
  [ -L "$outdir/link.json" ] || { report_fail $name "the link was replaced by a file" mesh; return; }
  grep -q certmesh-mesh "$outdir/real/m.json" || { report_fail $name "the link's target was not written" mesh; return; }
  cmp -s "$outdir/real/m.json" "$long" || { report_fail $name "the 255-byte name got other content" mesh; return; }
  [ "$(ls -A "$outdir/real")" = m.json ] || { report_fail $name "left $(ls -A "$outdir/real")" mesh; return; }
  echo "ok   $name"; passed=$((passed + 1))
}
symlink_through
kill_during_write() {  # kill -9 at any moment leaves nothing but (maybe) the finished output
  local name=output-kill-9-leaves-no-temporary k pid left at
  for k in 1 2 3 4 5 6; do  # the mesh takes about 0.3 s: kill at 0.05 .. 0.3 s
    at=$(printf '0.%02d' $((k * 5)))
    rm -rf "$outdir"; mkdir -p "$outdir"
    "$bin" mesh "$data/domains/notched_disc.json" -o "$out" -o "$outdir/o.msh" -o "$outdir/o.vtu" --quiet >/dev/null 2>&1 &
    pid=$!
    sleep "$at"
    kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
    left=$(ls -A "$outdir" | grep -v -x -e o.json -e o.msh -e o.vtu)
    [ -z "$left" ] || { report_fail $name "left $left after kill -9 at $at s" mesh; return; }
  done
  echo "ok   $name"; passed=$((passed + 1))
}
kill_during_write

# ---------------------------------------------------------------- verify
verify_bad() {  # name file code pattern...
  local name=$1 file=$2 code=$3; shift 3
  case "$file" in */*) ;; *) file=$hd/$file ;; esac
  expect "$name" "$code" "$(basename "$file")" "$@" -- verify "$file"
}
verify_bad verify-empty        empty.json 2
verify_bad verify-not-json     not_json.json 2
verify_bad verify-curve-file   crescent.json 2
verify_bad verify-truncated    "$data/verify/truncated.json" 2 "truncated.json:3:"
verify_bad verify-empty-object mesh_empty_object.json 2 '"format"'
verify_bad verify-node-range   mesh_node_out_of_range.json 2 "mesh_node_out_of_range.json:3:" "triangle 0"
verify_bad verify-node-negative mesh_negative_node.json 2 "mesh_negative_node.json:3:" "triangle 0"
verify_bad verify-node-count   mesh_wrong_node_count.json 2 "mesh_wrong_node_count.json:3:" "triangle 0"
verify_bad verify-zero-denominator mesh_zero_denominator.json 2 "mesh_zero_denominator.json:2:" "point 1"
verify_bad verify-huge-order   mesh_huge_order.json 2 "mesh_huge_order.json:1:" "order"
verify_bad verify-bad-curve-edge mesh_bad_curve_edge.json 2 "mesh_bad_curve_edge.json:4:" "curve edge 0"
verify_bad verify-msh-truncated truncated.msh 2 "truncated.msh:"
verify_bad verify-msh-node-range msh_node_out_of_range.msh 2 "msh_node_out_of_range.msh:12"
verify_bad verify-msh-nan      msh_nan.msh 2 "msh_nan.msh:7"
verify_bad verify-msh-huge-count msh_huge_count.msh 2 "msh_huge_count.msh:5"
verify_bad verify-deep-arrays  "$tmp/deep_arrays.json" 2
{ printf '{"format": '; head -c 100000 /dev/zero | tr '\0' '['; } > "$tmp/deep_mesh.json"
verify_bad verify-deep-mesh    "$tmp/deep_mesh.json" 2 "nesting"
verify_bad verify-missing      "$tmp/no_such_mesh.json" 2
expect verify-bad-curves 2 "not_json.json:1:1" -- verify "$data/verify/good_p2.json" --curves "$hd/not_json.json"
expect verify-moved-curves 1 -- verify "$data/verify/good_p2.json" --curves "$data/verify/moved_curves.json"
expect verify-rho-nan 2 "--rho" -- verify "$data/verify/good_p2.json" --rho NaN
expect verify-depth-huge 2 "--depth" -- verify "$data/verify/good_p2.json" --depth 99999999
expect verify-unknown-option 2 "--frob" -- verify "$data/verify/good_p2.json" --frob
expect verify-no-args 2 "mesh file" -- verify

# --- limits and outputs checked before any work, prompt limits (the reliability findings)
expect same-output-twice 2 "same file" -- mesh "$disc" -o "$out" -o "$out" --quiet
expect stats-onto-mesh 2 "same file" -- mesh "$disc" -o "$out" --stats "$out" --quiet
expect stdout-twice 2 "standard output" -- mesh "$disc" -o - -o - --quiet
expect same-file-two-spellings 2 "same file" -- mesh "$disc" -o "$out" -o "$outdir/../out/o.json" --quiet
expect order-12-msh-before-meshing 2 "order 6" "order 12" -- mesh "$disc" -o "$outdir/o.msh" --order 12 --quiet
# a hole 1e-12 from the boundary: far below 2^-20 of the drawing, refused by name at once
# (the margin would ask for ever smaller envelopes); 1e-5 from it the margin asks for tens of
# thousands of pieces and the limits stop step 2, promptly (it used to run past 60 s)
hole_near='[{"type":"Line","start":[0,0],"end":[1,0]},{"type":"Line","start":[1,0],"end":[1,1]},{"type":"Line","start":[1,1],"end":[0,1]},{"type":"Line","start":[0,1],"end":[0,0]},{"type":"Line","start":[0.25,GAP],"end":[0.25,0.5]},{"type":"Line","start":[0.25,0.5],"end":[0.75,0.5]},{"type":"Line","start":[0.75,0.5],"end":[0.75,GAP]},{"type":"Line","start":[0.75,GAP],"end":[0.25,GAP]}]'
echo "${hole_near//GAP/0.000000000001}" > "$tmp/hole_near_side.json"
echo "${hole_near//GAP/0.00001}" > "$tmp/hole_1e-5_from_side.json"
expect hole-near-side-refused 2 "curve 0 (curve_id 0)" "curve 7 (curve_id 7)" "come within about" -- mesh "$tmp/hole_near_side.json" -o "$out" --quiet
case_limit=20 expect hole-near-side-max-elements 3 "--max-elements" -- mesh "$tmp/hole_1e-5_from_side.json" -o "$out" --quiet --max-elements 2000
case_limit=20 expect hole-near-side-time-limit 3 "--time-limit" -- mesh "$tmp/hole_1e-5_from_side.json" -o "$out" --quiet --time-limit 1
# the limits stop a run on 4 threads as promptly (a worker's LimitError reaches the CLI)
case_limit=20 expect hole-near-side-time-limit-threads 3 "--time-limit" -- mesh "$tmp/hole_1e-5_from_side.json" -o "$out" --quiet --time-limit 1 --threads 4
case_limit=20 expect hole-near-side-max-elements-threads 3 "--max-elements" -- mesh "$tmp/hole_1e-5_from_side.json" -o "$out" --quiet --max-elements 2000 --threads 4
case_limit=20 expect constructed-bits 3 "--max-bits" -- mesh "$data/domains/notched_disc.json" -o "$out" --quiet --max-bits 100
expect pslg-angle-beyond-chew 2 "28.6" "--force" -- pslg "$data/pslg/square.poly" -o "$outdir/sq" --min-angle 40
case_limit=20 expect pslg-angle-forced-time-limit 3 "--time-limit" -- pslg "$data/pslg/square.poly" -o "$outdir/sq" --min-angle 59.9 --force --time-limit 1 --quiet
expect pslg-hopeless-area 3 "--max-points" -- pslg "$data/pslg/square.poly" -o "$outdir/sq" --max-area 1e-30 --quiet
expect pslg-output-dir-missing 2 "sq.1.node" -- pslg "$data/pslg/square.poly" -o "$tmp/none/sq" --quiet
expect stats-output-missing-dir 2 "$tmp/none/h.svg" -- stats "$data/verify/good_p2.json" -o "$tmp/none/h.svg"
expect render-output-missing-dir 2 "$tmp/none/p.svg" -- render "$data/verify/good_p2.json" -o "$tmp/none/p.svg"

echo "hostile: $passed passed, $failed failed"
[ $failed -eq 0 ]
