#!/usr/bin/env bash
# The end-to-end rows of the README's speed table, in one run: wall time and
# peak resident memory (/usr/bin/time) of the release binary on
# - a 10 000-fin case (`run --csv`),
# - `screen` of 50 case files x 21 NDs (the paper seal, ND 0-20, repeated),
# - `run examples/uncertainty.toml --samples 100000`,
# - 11 fins over 100 000 NDs, `run --json` and `run --csv` (streamed in
#   blocks of modes: memory flat in the number of modes),
# - `map --n 4000` (16 million CSV rows).
# - 1001 fins over 1000 NDs, `run --csv` (each mode solved once),
# The NumPy comparison is benches/compare_numpy.sh; the criterion rows are
# `cargo bench -p seal-flutter-benches`.
# Usage: benches/end_to_end.sh
#        BASE=path/to/other/seal-flutter benches/end_to_end.sh
# With BASE, every row is measured for both binaries in turns, best of 5
# each (this machine's speed drifts within a run: compare in one run).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
# shellcheck source=benches/cases.sh
source benches/cases.sh
bin=target/release/seal-flutter
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

once() { # command... -> "seconds kB"
  { /usr/bin/time -f "%e %M" "$@" >/dev/null; } 2>&1 | tail -1
}

measure() { # label, binary, arguments...
  local label="$1" run="$2"
  shift 2
  if [ -z "${BASE:-}" ]; then
    read -r s kb <<<"$(once "$run" "$@")"
    printf '%-44s %8s s %10s kB\n' "$label" "$s" "$kb"
    return
  fi
  local best=999 best_base=999 kb kb_base s
  for _ in 1 2 3 4 5; do
    read -r s kb_base <<<"$(once "$BASE" "$@")"
    best_base=$(awk -v a="$s" -v b="$best_base" 'BEGIN { print (a < b) ? a : b }')
    read -r s kb <<<"$(once "$run" "$@")"
    best=$(awk -v a="$s" -v b="$best" 'BEGIN { print (a < b) ? a : b }')
  done
  printf '%-44s %8s s %10s kB   base %8s s %10s kB\n' "$label" "$best" "$kb" "$best_base" "$kb_base"
}

# A 10 000-fin labyrinth: the four-fin example's cavity, P0 = 3e5 Pa.
{
  sed -n '/^\[gas\]/,/^\[geometry\]/p' examples/four-fin.toml | sed '$d'
  printf '[geometry]\nradius = 0.12\npitch = 7.9e-3\nheight = 5.0e-3\ngaps = ['
  for i in $(seq 1 10000); do printf '1.0e-4%s' "$([ "$i" -lt 10000 ] && echo ', ')"; done
  printf ']\n\n[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\nnodal_diameters = [0, 2, 4, 6, 8, 10]\namplitude = 1.0e-6\n'
} >"$work/n10000.toml"

eleven_fins_nd100k >"$work/nd100k.toml"

# 1001 fins, P0 = 6e5 Pa, ND 0 .. 999.
{
  printf '[operating]\np0 = 6.0e5\nt0 = 300.0\npe = 1.0e5\n\n[geometry]\nradius = 0.12\npitch = 7.9e-3\nheight = 5.0e-3\ngaps = ['
  for i in $(seq 1 1001); do printf '1.0e-4%s' "$([ "$i" -lt 1001 ] && echo ', ')"; done
  printf ']\n\n[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\namplitude = 1.0e-6\nnodal_diameters = ['
  seq -s ', ' 0 999 | tr -d '\n'
  printf ']\n'
} >"$work/f1001.toml"

# 50 case files of 21 NDs each.
mkdir "$work/fleet"
for i in $(seq 1 50); do cp examples/paper-fig10.toml "$work/fleet/seal-$i.toml"; done

measure "10 000-fin case, run --csv" "$bin" run "$work/n10000.toml" --csv
measure "screen, 50 case files" "$bin" screen "$work/fleet"
measure "11 fins x 100 000 NDs, run --json" "$bin" run "$work/nd100k.toml" --json
measure "11 fins x 100 000 NDs, run --csv" "$bin" run "$work/nd100k.toml" --csv
measure "1001 fins x 1000 NDs, run --csv" "$bin" run "$work/f1001.toml" --csv
measure "uncertainty, 100 000 samples" "$bin" run examples/uncertainty.toml --samples 100000 --seed 1
measure "map --n 4000 (16 million rows)" "$bin" map --omega 10 --h-prime 2.5 \
  --eh-range=-2:1 --st-range 0.1:10 --n 4000 --out "$work/map4k.csv"
