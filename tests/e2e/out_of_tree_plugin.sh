#!/usr/bin/env bash
# Install duet to a temporary prefix, build examples/hello-plugin against it with
# find_package(duet), load it with --plugin-path and call it from Lua.
set -euo pipefail
build_dir=$1
source_dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build_dir" --prefix "$tmp/prefix" >/dev/null
cmake -S "$source_dir/examples/hello-plugin" -B "$tmp/hello" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/hello" >/dev/null
out=$("$tmp/prefix/bin/duet" --plugin-path "$tmp/hello" -e 'print(require("hello").greet("out of tree"))')
[ "$out" = "hello, out of tree" ] || { echo "unexpected output: $out"; exit 1; }
# The installed duet finds its own plug-ins and Lua modules from the prefix.
"$tmp/prefix/bin/duet" --plugins | grep -q "$tmp/prefix/lib/duet/plugins/viewer.so"
"$tmp/prefix/bin/duet" -e 'assert(package.path:find("'"$tmp"'/prefix/share/duet/lua", 1, true))'
echo "out-of-tree plug-in: ok"
