#!/usr/bin/env bash
# Side-by-side: `seal-flutter map --n N` against the NumPy baseline
# (benches/numpy_map.py N), same grid, both writing CSV.
# Usage: benches/compare_numpy.sh [N]   (needs numpy: pip install numpy, or
# PYTHON=path/to/venv/bin/python benches/compare_numpy.sh N)
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-1000}"
baseline="${BASELINE:-benches/numpy_map.py}"
out="$(mktemp -d)"
python="${PYTHON:-python3}"
"$python" -c "import numpy" 2>/dev/null || { echo "compare_numpy.sh: $python has no numpy (pip install numpy, or set PYTHON)" >&2; exit 2; }
cargo build --release --quiet
# Older OpenBLAS guards slow a current NumPy; unset them for this command only.
t_np=$( { env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/time -f "%e %M" \
  "$python" "$baseline" "$n" "$out/numpy.csv" >/dev/null; } 2>&1 | tail -1)
t_rs=$( { /usr/bin/time -f "%e %M" target/release/seal-flutter map --omega 10 --h-prime 2.5 \
  --eh-range -2:1 --st-range 0.1:10 --n "$n" --out "$out/rust.csv"; } 2>&1 | tail -1)
read -r np_s np_kb <<<"$t_np"
read -r rs_s rs_kb <<<"$t_rs"
echo "grid ${n}x${n}: numpy ${np_s} s (max RSS ${np_kb} KB), seal-flutter ${rs_s} s (max RSS ${rs_kb} KB)"
python3 - "$np_s" "$rs_s" <<'PY'
import sys
np_s, rs_s = float(sys.argv[1]), max(float(sys.argv[2]), 0.01)
print(f"speed-up: {np_s / rs_s:.0f}x (target >= 30x)")
PY
rm -rf "$out"
