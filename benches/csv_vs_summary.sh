#!/usr/bin/env bash
# Issue 40, item 7: `run --csv` of 11 fins x 10^5 NDs end to end against
# the summary solve of the same seal, 10^5 solves at ND 6 as criterion's
# `multi_fin_mode/summary/*` (examples/summary_per_mode.rs), in rounds of
# one each, taken one after the other: the ratio drifts less with this
# machine's speed than two numbers measured a minute apart. Prints each
# round and the median and range of the ratios.
# Usage: benches/csv_vs_summary.sh [ROUNDS]          (20 by default)
#        BASE=path/to/other/seal-flutter benches/csv_vs_summary.sh
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-20}"
cargo build --release --quiet
cargo build --release --quiet -p seal-flutter-benches --example summary_per_mode
# shellcheck source=benches/cases.sh
source benches/cases.sh
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
eleven_fins_nd100k >"$work/nd100k.toml"
bins=(target/release/seal-flutter ${BASE:+"$BASE"})

wall() { # command... -> seconds, to the microsecond
  local t0=$EPOCHREALTIME
  "$@" >/dev/null
  awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.4f", b - a }'
}

for _ in $(seq "$rounds"); do
  us=$(target/release/examples/summary_per_mode "$work/nd100k.toml")
  line="summary $us us/mode"
  for i in "${!bins[@]}"; do
    t=$(wall "${bins[$i]}" run "$work/nd100k.toml" --csv)
    r=$(awk -v t="$t" -v us="$us" 'BEGIN { printf "%.2f", t / (1e5 * us * 1e-6) }')
    line="$line | ${bins[$i]} $t s: ${r}x"
    echo "$r" >>"$work/ratios.$i"
  done
  echo "$line"
done
for i in "${!bins[@]}"; do
  sort -n "$work/ratios.$i" | awk -v b="${bins[$i]}" '{ r[NR] = $1 }
    END { printf "%s: median %.2fx of the summary per mode (%.2f-%.2fx, %d rounds)\n", b, r[int((NR + 1) / 2)], r[1], r[NR], NR }'
done
