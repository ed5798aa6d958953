#!/usr/bin/env bash
# Times whole commands the way docs/performance.md ("The whole command") reports them: RUNS runs of
# each (default 5), the median wall time and the median cpu time (user + sys), in seconds.
#   scripts/time_whole_command.sh NAME -- COMMAND...   (repeat "NAME -- COMMAND..." groups with ";;")
# Example:
#   scripts/torus_obj.py /tmp/torus100k.obj
#   scripts/time_whole_command.sh raster -- build/shadelab render /tmp/torus100k.obj -o /tmp/t.png \
#       --width 1920 --height 1080 -q
set -euo pipefail
runs=${RUNS:-5}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
name=$1; shift; [ "$1" = "--" ] && shift
walls=(); cpus=()
times=$(mktemp)
trap 'rm -f "$times"' EXIT
for ((i = 0; i < runs; ++i)); do
  /usr/bin/time -o "$times" -f "%e %U %S" "$@" >/dev/null 2>&1
  read -r wall user sys <"$times"
  walls+=("$wall"); cpus+=("$(echo "$user + $sys" | bc)")
done
printf '%-28s wall %6.2f s  cpu %6.2f s  (median of %d; walls: %s)\n' "$name" \
  "$(printf '%s\n' "${walls[@]}" | median)" "$(printf '%s\n' "${cpus[@]}" | median)" "$runs" "${walls[*]}"
