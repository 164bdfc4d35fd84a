#!/usr/bin/env python3
"""Speed of seal_flutter.point against the project's NumPy baseline, in one run.

Usage (from the repository root, with the package installed):
    python crates/seal-flutter-py/bench/bench_point.py [N]

Times, best of 7, for an N x N grid (default 1000: 1e6 points):
- point on the outer grid (Omega fixed, st[None, :], eh[:, None]): the fast path,
  with fresh outputs and with out= arrays reused (a sweep's steady state);
- the same with outputs=("w_tilde",), the one array a stability map needs
  and the one the Rust map kernel writes, fresh and into a reused out= array;
- outputs=("p_hat_c", "w_tilde"), what numpy_map.py computes;
- point on 1e6 fully broadcast elements (Omega an array too): the general path;
- benches/numpy_map.py N (its compute time, and its total with CSV).
The Rust map kernel's own figure is criterion's analytic/map/single_thread
(`cargo bench -p seal-flutter-benches --bench analytic`), measured in the same run.
"""
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

import seal_flutter as sf

ROOT = pathlib.Path(__file__).resolve().parents[3]


def best(f, repeat=7):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    eh = np.linspace(-2.0, 1.0, n)
    st = np.geomspace(0.1, 10.0, n)
    points = n * n
    t_outer = best(lambda: sf.point(10.0, st[None, :], eh[:, None], 2.5))
    out = tuple(np.empty((n, n)) for _ in range(3))
    t_out = best(lambda: sf.point(10.0, st[None, :], eh[:, None], 2.5, out=out))
    t_w = best(lambda: sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",)))
    w_out = (np.empty((n, n)),)
    t_w_out = best(lambda: sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=w_out))
    t_cw = best(lambda: sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("p_hat_c", "w_tilde")))
    omega = np.full((n, n), 10.0)
    t_general = best(lambda: sf.point(omega, st[None, :], eh[:, None], 2.5))
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")}
    out = subprocess.run(
        [sys.executable, str(ROOT / "benches" / "numpy_map.py"), str(n), os.devnull],
        capture_output=True, text=True, env=env, check=True,
    ).stdout
    vals = dict(line.split() for line in out.splitlines())
    np_compute, np_total = float(vals["compute_s"]), float(vals["total_s"])
    print(f"grid {n}x{n} = {points:.0e} points")
    print(f"point, outer grid (fast path):   {t_outer * 1e3:8.2f} ms  {t_outer / points * 1e9:6.2f} ns/point")
    print(f"point, outer grid, out= reused: {t_out * 1e3:8.2f} ms  {t_out / points * 1e9:6.2f} ns/point")
    print(f"point, W~ only (fast path):      {t_w * 1e3:8.2f} ms  {t_w / points * 1e9:6.2f} ns/point")
    print(f"point, W~ only, out= reused:    {t_w_out * 1e3:8.2f} ms  {t_w_out / points * 1e9:6.2f} ns/point")
    print(f"point, p^_c and W~ (as NumPy):  {t_cw * 1e3:8.2f} ms  {t_cw / points * 1e9:6.2f} ns/point")
    print(f"point, general broadcast:        {t_general * 1e3:8.2f} ms  {t_general / points * 1e9:6.2f} ns/point")
    print(f"numpy_map.py compute only:       {np_compute * 1e3:8.2f} ms  (p^_c and W~ only)")
    print(f"numpy_map.py with CSV:           {np_total * 1e3:8.2f} ms")
    print(f"speed-up on NumPy's own outputs (p^_c and W~): {np_compute / t_cw:.1f}x")
    print(f"speed-up of W~ only: {np_compute / t_w:.1f}x on the computation ({np_compute / t_w_out:.1f}x with out=)")
    print(f"speed-up of the fast path: {np_compute / t_outer:.1f}x on the computation ({np_compute / t_out:.1f}x with out=), {np_total / t_outer:.0f}x end to end")


if __name__ == "__main__":
    main()
