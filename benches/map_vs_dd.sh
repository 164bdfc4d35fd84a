#!/usr/bin/env bash
# `map --n 1000` with its CSV against `dd` writing the same number of bytes
# to the same folder, measured side by side in one run, median of three
# each (the README's speed table, docs: issue "the map at the write limit").
# Usage: benches/map_vs_dd.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-1000}"
cargo build --release --quiet
bin="${SEAL_FLUTTER_BIN:-target/release/seal-flutter}"
work="$(mktemp -d "${TMPDIR:-/tmp}/map-vs-dd.XXXXXX")"
trap 'rm -rf "$work"' EXIT
median() { sort -g | sed -n 2p; }
secs() { # wall seconds of one command, to the millisecond
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", b - a }'
}
args=(map --omega 10 --h-prime 2.5 --eh-range=-2:1 --st-range 0.1:10 --n "$n")
"$bin" "${args[@]}" --out "$work/map.csv" 2>/dev/null
bytes=$(stat -c %s "$work/map.csv")
blocks=$(( (bytes + 1048575) / 1048576 ))
dd_to() { dd if=/dev/zero of="$1" bs=1M count="$blocks" status=none; }
# Replacing an existing file of the same size (map: a temporary renamed over
# it; dd: O_TRUNC), writing to a new name, and map's formatting alone.
map_t=$(for _ in 1 2 3; do secs "$bin" "${args[@]}" --out "$work/map.csv"; done | median)
dd_t=$(dd_to "$work/dd.bin"; for _ in 1 2 3; do secs dd_to "$work/dd.bin"; done | median)
map_new=$(for _ in 1 2 3; do rm -f "$work/new.csv"; secs "$bin" "${args[@]}" --out "$work/new.csv"; done | median)
dd_new=$(for _ in 1 2 3; do rm -f "$work/new.bin"; secs dd_to "$work/new.bin"; done | median)
map_null=$(for _ in 1 2 3; do secs "$bin" "${args[@]}" --out /dev/null; done | median)
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "inf" }'; }
printf 'map --n %s: %s bytes in %s s; dd the same bytes: %s s; ratio %s\n' "$n" "$bytes" "$map_t" "$dd_t" "$(ratio "$map_t" "$dd_t")"
printf 'to a new name: map %s s, dd %s s, ratio %s; map formatting alone (--out /dev/null): %s s\n' \
  "$map_new" "$dd_new" "$(ratio "$map_new" "$dd_new")" "$map_null"
