#!/usr/bin/env bash
# cmake --install into a temporary prefix, then build and run a consumer with find_package(shadelab).
set -euo pipefail
build_dir=$1
source_dir=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/shadelab"
test -f "$work/prefix/include/shadelab/render/render.hpp"
cmake -S "$source_dir/consumer" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
"$work/prefix/bin/shadelab" --version
# The scene library is installed beside the binary and found from there, by name.
scenes=$(SHADELAB_SCENES= "$work/prefix/bin/shadelab" scenes)
grep "lecture/inverse-square" <<<"$scenes" >/dev/null
grep "share/shadelab/scenes" <<<"$scenes" >/dev/null  # the installed folder, not the source tree's
SHADELAB_SCENES= "$work/prefix/bin/shadelab" render lecture/inverse-square -q --width 32 --height 24 -o "$work/inverse-square.png"
test -s "$work/inverse-square.png"
