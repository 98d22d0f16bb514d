#!/usr/bin/env bash
# Builds test/consumer against certmesh twice and runs it on a test domain:
#   1. installed: `meson install --destdir` of BUILD_DIR, found through pkg-config
#   2. as a subproject: a copy of the source tree in the consumer's subprojects/
# args: BUILD_DIR SOURCE_ROOT
set -euo pipefail
build=$(cd "${1:?build dir}" && pwd); root=$(cd "${2:?source root}" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
domain=$root/test/data/domains/disc4.json

# 1. installed, through pkg-config
meson install -C "$build" --destdir "$tmp/dest" --no-rebuild --quiet
pc=$(dirname "$(find "$tmp/dest" -name certmesh.pc | head -1)")
libdir=$(dirname "$(find "$tmp/dest" -name 'libcertmesh.so*' | head -1)")
[ -f "$tmp/dest/usr/local/include/certmesh/certmesh.hpp" ] || { echo "umbrella header not installed"; exit 1; }
if find "$tmp/dest" -path '*include/certmesh/*' -name 'step*.hpp' | grep -q .; then
  echo "private step headers were installed"; exit 1
fi
PKG_CONFIG_PATH=$pc PKG_CONFIG_SYSROOT_DIR=$tmp/dest \
  meson setup "$tmp/b-pkg" "$root/test/consumer" -Dvia=pkg-config >"$tmp/setup-pkg.log" 2>&1 \
  || { cat "$tmp/setup-pkg.log"; exit 1; }
ninja -C "$tmp/b-pkg" >"$tmp/build-pkg.log" 2>&1 || { cat "$tmp/build-pkg.log"; exit 1; }
out=$(LD_LIBRARY_PATH=$libdir "$tmp/b-pkg/consumer" "$domain")
echo "pkg-config: $out"
[[ $out == *PASS ]]

# 2. as a subproject (a copy of the tree without build folders); plain (-O0, no debug
#    information) builds fastest
mkdir -p "$tmp/c/subprojects/certmesh"
cp -r "$root/test/consumer/." "$tmp/c/"
tar -C "$root" --exclude='./build*' --exclude='./.git' -cf - . | tar -C "$tmp/c/subprojects/certmesh" -xf -
meson setup "$tmp/b-sub" "$tmp/c" -Dvia=subproject --buildtype=plain >"$tmp/setup-sub.log" 2>&1 \
  || { cat "$tmp/setup-sub.log"; exit 1; }
if grep -qi "warning" "$tmp/setup-sub.log"; then grep -i warning "$tmp/setup-sub.log"; fi
ninja -C "$tmp/b-sub" consumer >"$tmp/build-sub.log" 2>&1 || { tail -30 "$tmp/build-sub.log"; exit 1; }
out=$("$tmp/b-sub/consumer" "$domain")
echo "subproject: $out"
[[ $out == *PASS ]]
