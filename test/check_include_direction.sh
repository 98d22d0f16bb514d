#!/usr/bin/env bash
# Checks the module include rule of DESIGN.md: a file of module M (include/certmesh/M/
# or src/M/) may include certmesh headers only of M itself and of the modules M may use.
set -u
root=${1:?project root}
declare -A allowed=(
  [exact]="exact"
  [geom]="geom exact"
  [bezier]="bezier geom exact"
  [quality]="quality bezier geom exact"
  [cdt]="cdt geom exact"
  [envelope]="envelope quality bezier geom exact"
  [model]="model bezier geom exact"
  [domain]="domain model bezier geom exact"
  [verify]="verify quality model bezier geom exact"
  [io]="io model bezier geom exact"
  [pipeline]="pipeline domain envelope cdt quality model bezier geom exact"
  [cli]="cli pipeline verify io domain envelope cdt quality model bezier geom exact"
)
status=0
for module in "${!allowed[@]}"; do
  dirs=()
  for dir in "$root/include/certmesh/$module" "$root/src/$module"; do [ -d "$dir" ] && dirs+=("$dir"); done
  [ ${#dirs[@]} -gt 0 ] || continue
  # file:module pairs of every certmesh include, in one pass
  while IFS=: read -r file used; do
    if ! grep -qw "$used" <<<"${allowed[$module]}"; then
      echo "include direction violated: $file (module $module) includes certmesh/$used"
      status=1
    fi
  done < <(grep -rHoE '#include *[<"]certmesh/[a-z_]+/' "${dirs[@]}" | sed -E 's#:.*certmesh/([a-z_]+)/$#:\1#' | sort -u)
done
[ $status -eq 0 ] && echo "include direction respected"
exit $status
