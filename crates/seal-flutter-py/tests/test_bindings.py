"""The Python bindings against the command line's JSON, broadcasting, dtype
and shape errors, NaN/inf refusals, and the GIL released during the work."""

import functools
import json
import math
import os
import pathlib
import re
import shutil
import subprocess
import threading
import time

import numpy as np
import pytest

import seal_flutter as sf

ROOT = pathlib.Path(__file__).resolve().parents[3]


@functools.lru_cache(maxsize=None)
def _cli():
    """The current seal-flutter binary: $SEAL_FLUTTER_BIN, or the one cargo
    builds from this checkout now (a no-op after `cargo test --workspace`),
    so a stale target/release binary is never compared against. Skips only
    when there is no cargo to build it with."""
    env = os.environ.get("SEAL_FLUTTER_BIN")
    if env:
        return env
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("no cargo to build the seal-flutter binary (set SEAL_FLUTTER_BIN)")
    built = subprocess.run([cargo, "build", "--quiet", "-p", "seal-flutter"], cwd=ROOT, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    return str(ROOT / "target" / "debug" / "seal-flutter")


def cli_json(*args):
    out = subprocess.run([_cli(), *args, "--json"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def cli_error(*args):
    out = subprocess.run([_cli(), *args], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 2
    return out.stderr.strip().removeprefix("seal-flutter: error: ")


def test_flow_matches_the_cli_and_the_reference():
    v = cli_json("flow", "--pi-t", "2")
    r = sf.flow(2.0)
    assert r["h_prime"] == pytest.approx(2.87191, rel=5e-6)
    for key in ("pi_s", "pi_c", "h_prime"):
        assert r[key] == v[key]
    assert r["exit_choked"] is False and sf.flow(3.0)["exit_choked"] is True
    arr = sf.flow(np.array([[1.5, 2.0], [3.0, 4.0]]))
    assert arr["h_prime"].shape == (2, 2) and arr["h_prime"][0, 1] == r["h_prime"]
    assert arr["exit_choked"].dtype == np.bool_


@pytest.mark.filterwarnings("ignore:swirl_mach")
def test_point_matches_the_cli_for_every_model_and_with_swirl():
    for model in sf.MODELS:
        for st, swirl in [("2", "0"), ("inf", "0"), ("-1.5", "0.4"), ("1.5", "1.5")]:
            v = cli_json("point", "--omega", "10", "--st", st, "--eh", "-0.75", "--h-prime", "2.5",
                         "--model", model, "--swirl-mach", swirl)
            r = sf.point(10.0, float(st), -0.75, 2.5, model=model, swirl_mach=float(swirl))
            assert r["p_hat_c"] == v["p_hat_c"]
            assert r["w_tilde"] == v["w_tilde"]
            if v["p_hat_s"] is None:
                assert r["p_hat_s"] is None and model == "published"
            else:
                assert r["p_hat_s"] == v["p_hat_s"]
    # The paper's misprint example (docs/theory.md §4): opposite signs.
    assert sf.point(0.1, 1.0, -0.2, 2.5)["p_hat_c"] == pytest.approx(-0.00764, abs=1e-5)
    assert sf.point(0.1, 1.0, -0.2, 2.5, model="published")["p_hat_c"] == pytest.approx(0.00798, abs=1e-5)


def test_point_broadcasts_like_a_ufunc():
    omega = np.array([1.0, 10.0, 100.0])[:, None]
    st = np.geomspace(0.3, 10.0, 5)[None, :]
    r = sf.point(omega, st, -0.5, 2.5)
    assert r["w_tilde"].shape == (3, 5) and r["w_tilde"].dtype == np.float64
    for i in range(3):
        for j in range(5):
            one = sf.point(float(omega[i, 0]), float(st[0, j]), -0.5, 2.5)
            assert r["w_tilde"][i, j] == one["w_tilde"]
    # Integers are promoted; a 0-d input gives a float.
    assert isinstance(sf.point(10, 2, 0, 3)["p_hat_c"], float)
    # Large inputs (parallel path) equal the serial ones.
    big = np.linspace(0.5, 50.0, 100_000)
    w = sf.point(big, 1.3, -0.4, 2.5)["w_tilde"]
    assert w[12345] == sf.point(float(big[12345]), 1.3, -0.4, 2.5)["w_tilde"]


def test_the_general_path_reads_strided_views_in_place():
    # Reversed, stepped, transposed and 0-stride views, in three dimensions:
    # read through their strides, they give what contiguous copies give,
    # element by element in C order.
    rng = np.random.default_rng(7)
    omega = np.geomspace(0.1, 100.0, 24).reshape(2, 3, 4)[:, ::-1, :]
    st = np.linspace(-4.0, 4.0, 8)[::2] + 0.05
    eh = rng.uniform(-2.0, 1.0, (4, 3)).T[None, :, :]
    h = np.broadcast_to(np.array([1.5, 2.5, 4.0])[None, :, None], (2, 3, 4))
    mach = np.linspace(-0.2, 0.2, 12).reshape(3, 4)[::-1]
    r = sf.point(omega, st, eh, h, swirl_mach=mach)
    c = [np.ascontiguousarray(x) for x in np.broadcast_arrays(omega, st, eh, h, 1.4, mach)]
    assert not any(x.flags.c_contiguous for x in (omega, eh, mach))
    for key in ("p_hat_c", "p_hat_s", "w_tilde"):
        assert r[key].shape == (2, 3, 4) and r[key].flags.c_contiguous
    for idx in np.ndindex(2, 3, 4):
        one = sf.point(*(float(x[idx]) for x in c[:4]), swirl_mach=float(c[5][idx]))
        for key in ("p_hat_c", "p_hat_s", "w_tilde"):
            assert r[key][idx] == one[key], (idx, key)
    # An invalid element is named by its index in C order of the broadcast shape.
    bad = omega.copy()
    bad[1, 2, 3] = -1.0
    with pytest.raises(ValueError, match=r"^element 23: omega = -1"):
        sf.point(bad[:, ::-1, :][:, ::-1, :], st, eh, h)


def test_the_general_path_gives_the_same_bits_batched_or_point_by_point():
    # A row is read in batches of 64: a batch sharing (omega, h_prime, gamma)
    # without swirl is evaluated at once, any other point by point. Rows of
    # 192 repeat the same 64 (St, eh) (ND 0 and negative St among them); the
    # second batch of each row has one omega changed, so it runs point by
    # point, and the third has a swirl of -0.0 (no swirl, batched).
    st = np.tile(np.concatenate([[np.inf, -np.inf], np.geomspace(0.05, 20.0, 31), -np.geomspace(0.05, 20.0, 31)]), 3)
    eh = np.tile(np.linspace(-2.0, 1.5, 64), 3)
    for model in sf.MODELS:
        omega = np.full((4, 192), 10.0)
        omega[:, 64 + 63] = 11.0
        omega[1] = 0.01  # |Omega~ d| below 1: the other arm of the quotients
        mach = np.zeros(192)
        mach[128:] = -0.0
        r = sf.point(omega, st, eh, 2.5, model=model, swirl_mach=mach)
        for key in ("p_hat_c", "p_hat_s", "w_tilde"):
            if r[key] is None:  # Eq. 29 as printed has no in-phase part
                assert model == "published" and key == "p_hat_s"
                continue
            a, b, c = r[key][:, :63], r[key][:, 64:127], r[key][:, 128:191]
            assert np.array_equal(a.view(np.int64), b.view(np.int64)), (model, key)
            assert np.array_equal(a.view(np.int64), c.view(np.int64)), (model, key)
        one = sf.point(0.01, float(st[40]), float(eh[40]), 2.5, model=model)
        assert r["w_tilde"][1, 40] == one["w_tilde"]
    # A bad element inside a batch is named, whichever batch it is in.
    bad = np.tile(st[:64], 3)
    bad[70] = 0.0
    with pytest.raises(ValueError, match=r"^element 70: st = 0 "):
        sf.point(10.0, bad, eh, 2.5)


def test_shape_dtype_and_value_errors_are_value_errors_with_the_cli_message():
    with pytest.raises(ValueError, match="broadcast"):
        sf.point(np.ones(3), np.ones(4), 0.1, 2.5)
    with pytest.raises(ValueError, match="dtype"):
        sf.point(np.array([1 + 2j]), 1.0, 0.1, 2.5)
    with pytest.raises(ValueError, match="dtype"):
        sf.point("ten", 1.0, 0.1, 2.5)
    for bad in (math.nan, math.inf, -1.0, 0.0):
        with pytest.raises(ValueError, match="^element 1: omega = "):
            sf.point(np.array([1.0, bad]), 1.0, 0.1, 2.5)
    with pytest.raises(ValueError, match="h_prime = 0.5 is out of range"):
        sf.point(1.0, 1.0, 0.1, 0.5)
    for model in ("xx", "HO", "Cv"):
        with pytest.raises(ValueError, match="is unknown"):
            sf.point(1.0, 1.0, 0.1, 2.5, model=model)
        with pytest.raises(ValueError, match="is unknown"):
            sf.map(2.5, n=3, omega=1.0, model=model)


def test_errors_carry_the_cli_message_with_the_python_argument_names():
    msg = cli_error("flow", "--pi-t", "2", "--gamma", "1")
    with pytest.raises(ValueError) as e:
        sf.flow(2.0, gamma=1.0)
    assert str(e.value) == msg.replace("--gamma", "gamma")
    msg = cli_error("point", "--omega", "-1", "--st", "1", "--eh", "0.1", "--h-prime", "2.5")
    with pytest.raises(ValueError) as e:
        sf.point(-1.0, 1.0, 0.1, 2.5)
    assert str(e.value).endswith(msg.replace("--omega", "omega")) and "--" not in str(e.value)
    with pytest.raises(ValueError) as e:
        sf.flow(1.5, area_ratio=1e9)
    assert str(e.value).startswith("area_ratio = 1000000000 is out of range")


def test_critical_matches_the_cli():
    v = cli_json("critical", "--eh", "-1.2", "--h-prime", "2.5", "--k", "0.01")
    assert sf.critical(-1.2, 2.5, k=0.01) == v["st_critical"]
    assert sf.critical(-0.75, 2.5, omega=10.0) == pytest.approx([2.448868], rel=1e-6)
    assert sf.critical(-0.9, 2.5, omega=10.0) == []
    z = cli_json("critical", "--zero-nd", "--omega", "1", "--h-prime", "2.5")
    assert sf.critical_zero_nd(1.0, 2.5) == z["eh_critical"]
    with pytest.raises(ValueError, match="exactly one"):
        sf.critical(-1.0, 2.5)


def test_run_takes_a_path_a_toml_string_or_a_dict_like_the_cli():
    v = cli_json("run", "examples/four-fin.toml")
    by_path = sf.run(ROOT / "examples" / "four-fin.toml")
    assert by_path["modes"] == v["modes"] and by_path["steady"] == v["steady"]
    text = (ROOT / "examples" / "four-fin.toml").read_text()
    assert sf.run(text)["modes"] == v["modes"]
    case = {
        "operating": {"p0": 3.0e5, "t0": 300.0, "pe": 1.0e5},
        "geometry": {"radius": 0.12, "pitch": 7.9e-3, "height": 5.0e-3, "gaps": [1.0e-4] * 4},
        "mode": {"frequency": 2450.0, "torsion_centre": 3.95e-3, "nodal_diameters": [0, 2, 4, 6, 8, 10], "amplitude": 1.0e-3},
        "model": {"barotropy": "ho"},
    }
    assert sf.run(case)["modes"] == v["modes"]
    default = sf.run()
    assert len(default["modes"]) == 21
    with pytest.raises(ValueError, match="pe"):
        sf.run({**case, "operating": {"p0": 1e5, "t0": 300.0, "pe": 2e5}})
    with pytest.raises(ValueError, match="cannot read"):
        sf.run("no-such-file.toml")


def test_map_matches_point():
    w = sf.map(2.5, (-2.0, 1.0), (0.1, 10.0), n=7, omega=10.0)
    assert w.shape == (7, 7)
    eh, st = np.linspace(-2.0, 1.0, 7), np.geomspace(0.1, 10.0, 7)
    ref = sf.point(10.0, st[None, :], eh[:, None], 2.5)["w_tilde"]
    np.testing.assert_allclose(w, ref, rtol=1e-12, atol=0)
    with pytest.raises(ValueError, match="exactly one"):
        sf.map(2.5, n=3)


def test_the_gil_is_released_during_the_work():
    # While one thread evaluates a large array, another thread keeps running
    # Python code; if the GIL were held it would be starved.
    big = np.linspace(0.5, 50.0, 3_000_000)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=ticker)
    t.start()
    time.sleep(0.01)
    start = len(ticks)
    t0 = time.perf_counter()
    sf.point(big, 1.3, -0.4, 2.5)
    elapsed = time.perf_counter() - t0
    during = len(ticks) - start
    stop.set()
    t.join()
    assert elapsed > 0.02, "the work should take measurable time"
    assert during >= 3, f"the other thread ran {during} times in {elapsed:.3f} s"


def test_help_reads_well():
    doc = sf.point.__doc__
    assert "Omega" in doc and "swirl" in doc and "Returns" in doc
    assert sf.__doc__.startswith("seal_flutter")


@pytest.mark.filterwarnings("ignore:swirl_mach")
def test_the_outer_grid_fast_path_equals_the_per_point_path():
    st = np.geomspace(0.2, 8.0, 9)
    eh = np.linspace(-1.5, 1.0, 11)
    for model in sf.MODELS:
        for swirl in (0.0, 0.3, -0.8):
            fast = sf.point(10.0, st[None, :], eh[:, None], 2.5, model=model, swirl_mach=swirl)
            slow = sf.point(np.full((11, 9), 10.0), st[None, :], eh[:, None], 2.5, model=model, swirl_mach=swirl)
            for key in ("p_hat_c", "p_hat_s", "w_tilde"):
                if model == "published" and key == "p_hat_s":
                    assert fast[key] is None and slow[key] is None
                    continue
                assert fast[key].shape == (11, 9)
                np.testing.assert_allclose(fast[key], slow[key], rtol=1e-12, atol=1e-15)
            transposed = sf.point(10.0, st[:, None], eh[None, :], 2.5, model=model, swirl_mach=swirl)
            np.testing.assert_allclose(transposed["w_tilde"], slow["w_tilde"].T, rtol=1e-12, atol=1e-15)
    with pytest.raises(ValueError, match="^st = 0 is out of range"):
        sf.point(10.0, np.array([[0.0, 1.0]]), eh[:, None], 2.5)
    with pytest.raises(ValueError, match="^eh = not-a-number"):
        sf.point(10.0, st[None, :], np.array([[np.nan], [1.0]]), 2.5)


def test_out_writes_in_place_like_a_ufunc():
    st = np.geomspace(0.2, 8.0, 9)
    eh = np.linspace(-1.5, 1.0, 11)
    ref = sf.point(10.0, st[None, :], eh[:, None], 2.5, swirl_mach=0.2)
    out = tuple(np.empty((11, 9)) for _ in range(3))
    r = sf.point(10.0, st[None, :], eh[:, None], 2.5, swirl_mach=0.2, out=out)
    assert r["w_tilde"] is out[2]
    for key, o in zip(("p_hat_c", "p_hat_s", "w_tilde"), out):
        np.testing.assert_array_equal(o, ref[key])
    # The general path fills out too.
    gen = tuple(np.empty((11, 9)) for _ in range(3))
    sf.point(np.full((11, 9), 10.0), st[None, :], eh[:, None], 2.5, swirl_mach=0.2, out=gen)
    np.testing.assert_allclose(gen[2], ref["w_tilde"], rtol=1e-12, atol=1e-15)
    with pytest.raises(ValueError, match="out"):
        sf.point(10.0, st[None, :], eh[:, None], 2.5, out=(np.empty((2, 2)),) * 3)
    with pytest.raises(ValueError, match="out"):
        sf.point(10.0, st[None, :], eh[:, None], 2.5, out=tuple(np.empty((11, 9), dtype=np.float32) for _ in range(3)))


def test_outputs_selects_what_is_computed_and_returned():
    st = np.geomspace(0.2, 8.0, 9)
    eh = np.linspace(-1.5, 1.0, 11)
    ref = sf.point(10.0, st[None, :], eh[:, None], 2.5, swirl_mach=0.3)
    # The outer fast path, fresh and into out=, and the general path.
    only_w = sf.point(10.0, st[None, :], eh[:, None], 2.5, swirl_mach=0.3, outputs=("w_tilde",))
    assert set(only_w) == {"w_tilde"}
    np.testing.assert_array_equal(only_w["w_tilde"], ref["w_tilde"])
    w = np.full((11, 9), np.nan)
    r = sf.point(10.0, st[None, :], eh[:, None], 2.5, swirl_mach=0.3, outputs="w_tilde", out=(w,))
    assert r["w_tilde"] is w
    np.testing.assert_array_equal(w, ref["w_tilde"])
    two = sf.point(10.0, st[None, :], eh[:, None], 2.5, swirl_mach=0.3, outputs=("p_hat_s", "p_hat_c"))
    assert list(two) == ["p_hat_s", "p_hat_c"]
    np.testing.assert_array_equal(two["p_hat_s"], ref["p_hat_s"])
    general = sf.point(np.full((11, 9), 10.0), st[None, :], eh[:, None], 2.5, swirl_mach=0.3, outputs=["p_hat_c"])
    assert set(general) == {"p_hat_c"}
    np.testing.assert_allclose(general["p_hat_c"], ref["p_hat_c"], rtol=1e-12, atol=1e-15)
    # Unknown, repeated or no outputs, and an out= of the wrong count, are refused.
    for bad in (("w",), ("w_tilde", "w_tilde"), ()):
        with pytest.raises(ValueError, match="outputs"):
            sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=bad)
    with pytest.raises(ValueError, match="one per output"):
        sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=(w, w.copy()))


def test_python_parity_with_the_cli_policies():
    st = np.geomspace(0.2, 8.0, 9)
    eh = np.linspace(-1.5, 1.0, 11)
    # out= with one array (not a tuple), and arrays that share memory.
    w = np.empty((11, 9))
    with pytest.raises(ValueError, match="tuple"):
        sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=w)
    for shape in ((11, 9), (400, 300)):
        b = np.empty(shape)
        grid = (np.geomspace(0.2, 8.0, shape[1])[None, :], np.linspace(-1.5, 1.0, shape[0])[:, None])
        with pytest.raises(ValueError, match="share memory"):
            sf.point(10.0, *grid, 2.5, out=(b, b, b))
        with pytest.raises(ValueError, match="share memory"):
            sf.point(10.0, *grid, 2.5, outputs=("p_hat_c", "w_tilde"), out=(b, b[:, :]))
    # published has no p_hat_s: None by default, an error by name.
    r = sf.point(10.0, st[None, :], eh[:, None], 2.5, model="published")
    assert r["p_hat_s"] is None and r["w_tilde"].shape == (11, 9)
    assert sf.point(10.0, 2.0, -0.75, 2.5, model="published")["p_hat_s"] is None
    with pytest.raises(ValueError, match="no p_hat_s"):
        sf.point(10.0, 2.0, -0.75, 2.5, model="published", outputs=("p_hat_s",))
    # map: ranges of exactly two increasing numbers, an integer n from 2.
    for bad in ((1.0, -2.0), (-2.0, 1.0, 3.0), (1.0,), "ab"):
        with pytest.raises(ValueError, match="eh_range"):
            sf.map(2.5, eh_range=bad, n=3, omega=10.0)
    with pytest.raises(ValueError, match=r"st_range = \(-1, 10\) is out of range"):
        sf.map(2.5, st_range=(-1.0, 10.0), n=3, omega=10.0)
    for bad in (1, 10.9, True, 100_001, "7"):
        with pytest.raises(ValueError, match="^n = "):
            sf.map(2.5, n=bad, omega=10.0)
    assert sf.map(2.5, n=np.int64(3), omega=10.0).shape == (3, 3)
    # The swirl policy: refused from |M_s| = 10, warned above 0.3.
    with pytest.raises(ValueError, match="swirl_mach = 100 is out of range"):
        sf.point(10.0, 2.0, -0.75, 2.5, swirl_mach=100.0)
    with pytest.raises(ValueError, match="swirl_mach"):
        sf.point(10.0, st[None, :], eh[:, None], 2.5, swirl_mach=-10.0)
    with pytest.warns(UserWarning, match="low-Mach"):
        sf.point(10.0, 2.0, -0.75, 2.5, swirl_mach=0.5)
    msg = cli_error("point", "--omega", "10", "--st", "2", "--eh", "-0.75", "--h-prime", "2.5", "--swirl-mach", "100")
    assert "--swirl-mach = 100 is out of range" in msg


def test_allocation_failure_is_a_memory_error_not_a_panic():
    st = np.geomspace(0.1, 10.0, 100_000)
    eh = np.linspace(-2.0, 1.0, 100_000)
    # 1e10 points of three outputs: 240 GB, which numpy refuses.
    with pytest.raises(MemoryError):
        sf.point(10.0, st[None, :], eh[:, None], 2.5)
    with pytest.raises(MemoryError):
        sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",))


def test_run_takes_numpy_values_sweeps_and_samples_like_the_cli():
    case = {
        "operating": {"p0": np.float64(3.0e5), "t0": np.float32(300.0), "pe": 1.0e5},
        "geometry": {"radius": 0.12, "pitch": 7.9e-3, "height": 5.0e-3, "gaps": np.full(4, 1.0e-4)},
        "mode": {"frequency": 2450.0, "torsion_centre": 3.95e-3, "nodal_diameters": np.array([0, 2]), "amplitude": 1.0e-3},
    }
    r = sf.run(case)
    assert [m["nd"] for m in r["modes"]] == [0, 2]
    v = cli_json("run", "examples/sweep.toml")
    py = sf.run(ROOT / "examples" / "sweep.toml")
    assert py["sweep"] == v["sweep"]
    u = cli_json("run", "examples/uncertainty.toml", "--samples", "40", "--seed", "3")
    pu = sf.run(ROOT / "examples" / "uncertainty.toml", samples=40, seed=3)
    assert pu["uncertainty"] == u["uncertainty"]
    with pytest.raises(ValueError, match="uncertainty"):
        sf.run(ROOT / "examples" / "four-fin.toml", samples=10)
    with pytest.raises(ValueError, match="^samples = 0"):
        sf.run(samples=0)
    with pytest.raises(ValueError, match="current directory"):
        sf.run("examples/no-such-case.toml")


STRESS = [0, -1, 1e300, -1e300, 1e-300, math.nan, math.inf, -math.inf, 2, 0.5, -0.0, 1.0000000001, 100000,
          3.95e-3, True, "text", None, [1.0, 2.0], (), np.float32(2.0), np.array([[1.0], [2.0]]), np.int64(7)]


def _one_line_error(e):
    text = str(e)
    assert text and "\n" not in text and "panick" not in text.lower(), text
    assert not re.search(r"\bnan\b", text, re.IGNORECASE), text


def _finite(x):
    if x is None or isinstance(x, (bool, np.bool_)):
        return
    if isinstance(x, dict):
        for v in x.values():
            _finite(v)
    elif isinstance(x, (list, tuple)):
        for v in x:
            _finite(v)
    else:
        arr = np.asarray(x)
        if arr.dtype.kind in "fc":
            assert np.all(np.isfinite(arr)), x


@pytest.mark.filterwarnings("ignore:swirl_mach")
def test_argument_fuzzing_gives_finite_results_or_one_line_value_errors():
    rng = np.random.default_rng(0x5EA1)
    calls = [
        lambda v: sf.flow(v[0], gamma=v[1], area_ratio=v[2]),
        lambda v: sf.point(v[0], v[1], v[2], v[3], gamma=v[4], swirl_mach=v[5]),
        lambda v: sf.point(v[0], v[1], v[2], v[3], model=str(v[4])),
        lambda v: sf.critical(v[0], v[1], k=v[2]),
        lambda v: sf.critical(v[0], v[1], omega=v[2], model="cv"),
        lambda v: sf.critical_zero_nd(v[0], v[1]),
        lambda v: sf.map(v[0], eh_range=(v[1], v[2]), st_range=(v[3], v[4]), n=3, omega=v[5]),
        lambda v: sf.map(2.5, n=v[0], k=v[1]),
    ]
    for i in range(3000):
        call = calls[i % len(calls)]
        v = [STRESS[j] for j in rng.integers(0, len(STRESS), size=6)]
        try:
            _finite(call(v))
        except (ValueError, TypeError, MemoryError) as e:
            _one_line_error(e)


def test_every_python_argument_matches_the_cli():
    # flow: area_ratio and gamma.
    for ar, g in [(0.5, 1.4), (2.0, 1.3), (1.0, 5 / 3)]:
        v = cli_json("flow", "--pi-t", "2.5", "--area-ratio", repr(ar), "--gamma", repr(g))
        r = sf.flow(2.5, gamma=g, area_ratio=ar)
        for key in ("pi_s", "pi_c", "h_prime"):
            assert r[key] == v[key], (ar, g, key)
    # critical: k with every model, omega with every model.
    for model in sf.MODELS:
        v = cli_json("critical", "--eh=-1.2", "--h-prime", "2.5", "--k", "0.02", "--model", model)
        assert sf.critical(-1.2, 2.5, k=0.02, model=model) == v["st_critical"], model
        v = cli_json("critical", "--eh=-0.5", "--h-prime", "3", "--omega", "4", "--model", model, "--gamma", "1.3")
        assert sf.critical(-0.5, 3.0, omega=4.0, gamma=1.3, model=model) == v["st_critical"], model
    # point: gamma as well as the model.
    v = cli_json("point", "--omega", "2", "--st", "1.5", "--eh", "0.3", "--h-prime", "4", "--gamma", "1.3", "--model", "isothermal")
    r = sf.point(2.0, 1.5, 0.3, 4.0, gamma=1.3, model="isothermal")
    assert (r["p_hat_c"], r["w_tilde"]) == (v["p_hat_c"], v["w_tilde"])


def test_run_takes_a_case_from_the_drawing():
    # docs/theory.md section 13: ND 4 is unstable from the drawing.
    case = {
        "operating": {"p0": 3.0e5, "t0": 300.0, "pe": 1.0e5},
        "geometry": {"radius": 0.12, "pitch": 3.175e-3, "height": 3.175e-3,
                     "clearances": [0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3], "tip_width": 0.15e-3},
        "discharge": {"model": "laby3", "carry_over": "vermes"},
        "mode": {"frequency": 2450.0, "torsion_centre": -9.525e-3, "nodal_diameters": [0, 4], "amplitude": 1.0e-3},
    }
    r = sf.run(case)
    w = {m["nd"]: m["work_per_cycle"] / 1e-6 for m in r["modes"]}
    assert w[0] == pytest.approx(155.276056, rel=2e-8) and w[4] == pytest.approx(94.8600005, rel=2e-8)
    assert [round(f["kappa"], 8) for f in r["steady"]["fin_gaps"]] == [1.00801154, 1.29016118, 1.24531953, 1.29016118]
    cli = cli_json("run", "examples/from-drawing.toml")
    assert r["steady"]["fin_gaps"] == cli["steady"]["fin_gaps"]


def test_effective_gaps_from_the_drawing_match_the_case():
    g = sf.effective_gaps([0.30e-3, 0.30e-3, 0.25e-3, 0.30e-3], 0.15e-3, 3.175e-3)
    cli = cli_json("run", "examples/from-drawing.toml")["steady"]["fin_gaps"]
    for key in ("cd", "carry_over_factor", "kappa", "effective_gap", "gap_sensitivity"):
        assert list(g[key]) == [f[key] for f in cli], key
    none = sf.effective_gaps([0.3e-3, 0.3e-3], [0.15e-3, 0.15e-3], 3.175e-3, model="constant", cd=0.7, carry_over="none")
    assert list(none["effective_gap"]) == [0.7 * 0.3e-3, 0.7 * 0.3e-3] and list(none["kappa"]) == [1.0, 1.0]
    with pytest.raises(ValueError, match="carry_over"):
        sf.effective_gaps([0.3e-3, 2.8e-3], 0.15e-3, 3.175e-3)
    with pytest.raises(ValueError, match="cd is for"):
        sf.effective_gaps([0.3e-3, 0.3e-3], 0.15e-3, 3.175e-3, cd=0.7)
    with pytest.raises(ValueError, match="clearances"):
        sf.effective_gaps([0.3e-3, -1.0], 0.15e-3, 3.175e-3)


def test_effective_gaps_refuse_a_correlation_where_it_means_nothing():
    # w/c = 10: the Laby3 polynomial gives C_d = 1.515 and kappa = -3.3.
    with pytest.raises(ValueError, match=r"fin 1: w/c = 10 gives C_d = 1\.51"):
        sf.effective_gaps([1.5e-5] * 4, 1.5e-4, 3.175e-3)
    # w/c = 8: C_d = 0.84771 and kappa of fin 1 = 0.0524, beyond the fit:
    # computed, with a ModelRangeWarning naming that fin only.
    with pytest.warns(sf.ModelRangeWarning, match=r"fin 1 \(w/c = 8\)") as record:
        g = sf.effective_gaps([1.5e-5, 3e-4], 1.2e-4, 3.175e-3)
    assert g["kappa"][0] == pytest.approx(0.0524118, abs=1e-6)
    assert all("fin 2" not in str(w.message) for w in record)
    # Inside the fit: no warning at all.
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sf.effective_gaps([0.3e-3] * 3, 0.15e-3, 3.175e-3)


def test_effective_gaps_refuse_malformed_lists():
    for bad in ([0.3e-3], [], [[0.3e-3, 0.3e-3], [0.3e-3, 0.3e-3]]):
        with pytest.raises(ValueError, match="clearances: expected a 1-D list of at least 2"):
            sf.effective_gaps(bad, 0.15e-3, 3.175e-3)
    with pytest.raises(ValueError, match="cd: expected one number for every fin or a 1-D list of 3"):
        sf.effective_gaps([0.3e-3] * 3, 0.15e-3, 3.175e-3, model="constant", cd=[0.7])
    with pytest.raises(ValueError, match="tip_widths: expected one number for every fin or a 1-D list of 3"):
        sf.effective_gaps([0.3e-3] * 3, [[0.15e-3] * 3], 3.175e-3)
    # One value for every fin is what a scalar says.
    g = sf.effective_gaps([0.3e-3] * 3, 0.15e-3, 3.175e-3, model="constant", cd=0.7, carry_over="none")
    assert list(g["cd"]) == [0.7] * 3


def test_run_takes_a_stepped_seal_and_rigid_motions():
    # docs/theory.md section 14: the stepped reference seal, a rotation about
    # (-2L, 0.10 m) and a pure axial motion, W per unit amplitude squared.
    geometry = {"tip_radii": [0.120, 0.122, 0.124, 0.126], "pitch": 7.9e-3, "height": 5e-3, "gaps": [1e-4] * 4}
    base = {"gas": {"gamma": 1.4, "r_gas": 287.05}, "operating": {"p0": 3e5, "t0": 300.0, "pe": 1e5}, "geometry": geometry}
    rot = dict(base, mode={"frequency": 2450.0, "torsion_centre": -15.8e-3, "torsion_centre_radius": 0.10,
                           "nodal_diameters": [0, 4], "amplitude": 1e-5})
    w = [m["work_per_cycle"] / 1e-10 for m in sf.run(rot)["modes"]]
    assert w == pytest.approx([776.30181, 1466.37281], rel=1e-8)
    axial = dict(base, modes=[{"nd": [0, 4], "frequency": 2450.0, "motion": {"axial": 1.0}, "amplitude": 1e-5}])
    r = sf.run(axial)
    assert [m["work_per_cycle"] / 1e-10 for m in r["modes"]] == pytest.approx([-14079.3394, -64529.7537], rel=1e-8)
    assert r["modes"][0]["motion"]["area_change"] == pytest.approx([0.002, 0.002, 0.002], rel=1e-12)
    cli = cli_json("run", "examples/stepped.toml")
    assert sf.run(ROOT / "examples" / "stepped.toml")["modes"] == cli["modes"]
    with pytest.raises(ValueError, match="torsion_centre_radius is missing"):
        sf.run(dict(base, mode={"frequency": 2450.0, "torsion_centre": 0.0, "nodal_diameters": [0]}))
    # Equal radii with fin 3 facing a riser: the rotation needs r_c too, and
    # that fin's gap change is theta (R - r_c) = 0.02 m per radian.
    riser = {"radius": 0.12, "pitch": 7.9e-3, "height": 5e-3, "gaps": [1e-4] * 4,
             "land_normals": [[0.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.0, 1.0]]}
    with pytest.raises(ValueError, match="land normal is not the radial one"):
        sf.run(dict(base, geometry=riser, mode={"frequency": 2450.0, "torsion_centre": 0.0, "nodal_diameters": [0]}))
    r = sf.run(dict(base, geometry=riser, mode=dict(rot["mode"])))
    assert r["modes"][0]["motion"]["gap_change"][2] == pytest.approx(0.02, rel=1e-12)
    # The estimated swirl balances torques (section 14): seal-flow's
    # independent generator gives these stationary swirls, and a vibrating
    # rotor's frame takes off its surface speed at each cavity's mean radius.
    swirl = {"rotor_speed": 1500.0, "inlet_ratio": 0.3, "fins_on": "rotor", "vibrating": "rotor"}
    steady = sf.run(dict(rot, swirl=swirl))["steady"]
    assert steady["cavity_swirl_stationary"] == pytest.approx([76.573174, 89.162612, 96.816807], abs=2e-6)
    assert steady["cavity_swirl"] == pytest.approx(
        [u - 1500.0 * r for u, r in zip(steady["cavity_swirl_stationary"], [0.121, 0.123, 0.125])], abs=1e-9)


def test_report_writes_the_same_page_as_the_cli(tmp_path):
    out = tmp_path / "r.html"
    sf.report(ROOT / "examples" / "paper-fig10.toml", out)
    cli = tmp_path / "cli.html"
    done = subprocess.run([_cli(), "run", "examples/paper-fig10.toml", "--report", str(cli)], cwd=ROOT, capture_output=True)
    assert done.returncode == 0, done.stderr
    assert out.read_bytes() == cli.read_bytes()
    html = out.read_text()
    assert "UNSTABLE: 15 of 21 modes unstable; least stable ND 6 at 2450.000 Hz" in html and "<script" not in html.lower()
    # A dict case and a Monte Carlo; the report may not overwrite its case.
    sf.report({"operating": {"p0": 2e5, "t0": 300.0, "pe": 1e5},
               "geometry": {"radius": 0.12, "pitch": 7.9e-3, "height": 5e-3, "gap_inlet": 1e-4, "gap_exit": 1e-4},
               "mode": {"frequency": 2450.0, "torsion_centre": 3.95e-3, "nodal_diameters": [0, 6]}}, tmp_path / "d.html")
    assert "id=\"fig-modes\"" in (tmp_path / "d.html").read_text()
    case = tmp_path / "c.toml"
    case.write_text((ROOT / "examples" / "paper-fig10.toml").read_text())
    with pytest.raises(ValueError, match="case file"):
        sf.report(case, case)
    with pytest.raises(ValueError, match="samples needs an \\[uncertainty\\] section"):
        sf.report(case, tmp_path / "u.html", samples=10)
    # A stepped seal's report shows the rigid motion and the shape it gave
    # (dH_1 = z_c - xi_1 = -2L + 1.5L = -3.95e-3 m), as the CLI's does.
    sf.report(ROOT / "examples" / "stepped.toml", tmp_path / "s.html")
    html = (tmp_path / "s.html").read_text()
    assert "<h2>Mode shapes</h2>" in html and "about (z_c, r_c) = (-0.015800, 0.100000) m</td><td>-3.95000e-3</td>" in html


def test_point_out_takes_any_writable_float64_view():
    st = np.logspace(-1, 1, 50)
    eh = np.linspace(-2.0, 1.0, 40)
    ref = sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",))["w_tilde"]
    # A transposed (F-ordered) view and a strided view, written through.
    t = np.empty((50, 40)).T
    sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=(t,))
    assert np.array_equal(t, ref)
    big = np.zeros((80, 50))
    strided = big[::2]
    sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=(strided,))
    assert np.array_equal(big[::2], ref) and not big[1::2].any()
    # Unaligned arrays (a view of a bytes buffer at an odd offset) in and out:
    # contiguous but not aligned once gave "cols: expected a contiguous float64 array".
    buf = bytearray(8 * 50 + 1)
    st_u = np.frombuffer(buf, dtype=np.float64, count=50, offset=1)
    st_u[:] = st
    assert not st_u.flags.aligned
    got = sf.point(10.0, st_u[None, :], eh[:, None], 2.5, outputs=("w_tilde",))["w_tilde"]
    assert np.array_equal(got, ref)
    out_buf = bytearray(8 * 2000 + 1)
    out_u = np.frombuffer(out_buf, dtype=np.float64, count=2000, offset=1).reshape(40, 50)
    sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=(out_u,))
    assert np.array_equal(out_u, ref)
    with pytest.raises(ValueError, match="out: array 1 is read-only"):
        ro = np.empty((40, 50))
        ro.flags.writeable = False
        sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=(ro,))


def test_two_threads_sharing_one_out_array_are_told_so():
    st = np.logspace(-1, 1, 2000)
    eh = np.linspace(-2.0, 1.0, 1000)
    shared = np.empty((1000, 2000))
    errors = []

    def work():
        for _ in range(4):
            try:
                sf.point(10.0, st[None, :], eh[:, None], 2.5, outputs=("w_tilde",), out=(shared,))
            except ValueError as e:
                errors.append(str(e))

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    # Whichever calls collided were told in the user's words, never numpy's
    # "already borrowed while processing 'pc'".
    for e in errors:
        assert e.startswith("out: an array is being written by another call at the same time"), e


def test_report_with_samples_that_leave_the_model(tmp_path):
    case = tmp_path / "wide.toml"
    case.write_text(
        (ROOT / "examples" / "paper-fig10.toml").read_text()
        + '\n[uncertainty]\nfrequency = { dist = "normal", mean = 2450.0, sd = 2000.0 }\n'
    )
    out = tmp_path / "r.html"
    sf.report(case, out, samples=100)
    html = out.read_text()
    assert "of 100 samples left the model ([mode] frequency" in html
    assert "(5 %: left the model)" in html


def test_run_takes_honeycomb_lands():
    # docs/theory.md section 15: the four-fin reference seal over 3 mm cells,
    # W per unit amplitude squared (J/rad^2), to 1e-8 as the CLI gives it.
    geometry = {"radius": 0.12, "pitch": 3.175e-3, "height": 3.175e-3, "gaps": [0.20e-3, 0.18e-3, 0.16e-3, 0.19e-3]}
    base = {"gas": {"gamma": 1.4, "r_gas": 287.05}, "operating": {"p0": 3e5, "t0": 300.0, "pe": 1e5},
            "geometry": geometry,
            "mode": {"frequency": 2450.0, "torsion_centre": -9.525e-3, "nodal_diameters": [0, 4, 8], "amplitude": 1e-5}}
    works = lambda case: [m["work_per_cycle"] / 1e-10 for m in sf.run(case)["modes"]]
    cells = {"cell_depth": 3e-3, "open_fraction": 0.88}
    assert works(dict(base, honeycomb=cells)) == pytest.approx([88.1639923, 110.217424, -528.087792], rel=1e-8)
    assert works(dict(base, honeycomb=dict(cells, cell_process="isothermal"))) == pytest.approx(
        [77.8877721, 96.6573405, -621.238733], rel=1e-8)
    assert works(dict(base, honeycomb=dict(cells, land_speed=-150.0))) == pytest.approx(
        [88.1639923, 99.1148800, -332.900612], rel=1e-8)
    assert works(dict(base, honeycomb=dict(cells, cell_depth=[3e-3, 0.0, 3e-3])))[1] == pytest.approx(104.566092, rel=1e-8)
    r = sf.run(dict(base, honeycomb=cells))
    assert r["steady"]["honeycomb"]["cell_volume_ratio"] == pytest.approx([0.8314961] * 3, rel=1e-7)
    # The stepped seal of section 14 over 2.5 mm cells (phi_k = 0.45).
    stepped = {"gas": base["gas"], "operating": base["operating"],
               "geometry": {"tip_radii": [0.120, 0.122, 0.124, 0.126], "pitch": 7.9e-3, "height": 5e-3, "gaps": [1e-4] * 4},
               "mode": {"frequency": 2450.0, "torsion_centre": -15.8e-3, "torsion_centre_radius": 0.10,
                        "nodal_diameters": [0, 4], "amplitude": 1e-5},
               "honeycomb": {"cell_depth": 2.5e-3, "open_fraction": 0.9}}
    assert works(stepped) == pytest.approx([552.933980, 839.791142], rel=1e-8)
    # The example file gives what the command line gives.
    assert sf.run(ROOT / "examples" / "honeycomb.toml")["modes"] == cli_json("run", "examples/honeycomb.toml")["modes"]
    # Bad cells: the command line's one line, as a ValueError.
    with pytest.raises(ValueError, match=r"\[honeycomb\] open_fraction = 1.2 is out of range"):
        sf.run(dict(base, honeycomb=dict(cells, open_fraction=1.2)))
    with pytest.raises(ValueError, match=r"\[honeycomb\] land_speed"):
        sf.run(dict(base, honeycomb=cells, swirl={"cavity": 40.0}))


def test_calibrate_over_clearance_sets_carries_kappa_into_the_case():
    # docs/theory.md section 16: sets.csv is rig.toml's seal at clearances
    # x 0.95, 1 and 1.05 plus noise; kappa per fin from the three sets lies
    # within 3 standard errors of the Laby3/Vermes kappa it was made with
    # (docs/theory.md section 13's reference values), and the calibrated
    # case carries it as [discharge] model = "calibrated" at the nominal set.
    case = ROOT / "examples" / "calibration" / "rig.toml"
    r = sf.calibrate(case, ROOT / "examples" / "calibration" / "sets.csv", fit="gaps")
    assert [s["label"] for s in r["sets"]] == ["low", "nominal", "high"] and r["reference"] == 1
    drawn = np.array([1.00801154, 1.29016118, 1.24531953, 1.29016118])
    assert isinstance(r["kappa"], np.ndarray) and np.all(np.isfinite(r["kappa_std_errors"]))
    assert np.all(np.abs(r["kappa"] - drawn) < 3 * r["kappa_std_errors"]), (r["kappa"], r["kappa_std_errors"])
    assert 'model = "calibrated"' in r["calibrated_case"] and "kappa = [" in r["calibrated_case"]
    # One set: kappa is the case's discharge model's, with no error.
    one = sf.calibrate(case, ROOT / "examples" / "calibration" / "rig.csv", fit="gaps")
    assert one["kappa"] == pytest.approx(drawn, rel=1e-8) and np.all(np.isnan(one["kappa_std_errors"]))
    assert "discharge model" in one["kappa_source"]


def test_calibrate_gives_the_cli_numbers_and_takes_columns_as_a_dict():
    # docs/theory.md section 16: the example's rig data (made with
    # cd_scale = 0.93) through Python and the command line alike.
    case, data = ROOT / "examples" / "calibration" / "rig.toml", ROOT / "examples" / "calibration" / "rig.csv"
    r = sf.calibrate(case, data)
    cli = cli_json("calibrate", "examples/calibration/rig.toml", "--data", "examples/calibration/rig.csv")
    assert isinstance(r["sets"][0]["fit"]["values"], np.ndarray)
    assert r["sets"][0]["fit"]["values"][0] == cli["sets"][0]["fit"]["values"][0]
    assert abs(r["sets"][0]["fit"]["values"][0] - 0.93) < 1.96 * r["sets"][0]["fit"]["std_errors"][0]
    assert "cd_scale" in r["calibrated_case"] and r["after"] == cli["after"]
    # The model's own data as a dict of columns, one pressure not measured:
    # the gaps of examples/four-fin.toml back to 1e-12.
    cols = {"p0": [], "t0": [], "pe": [], "m_dot": [], "p1": [], "p2": [], "p3": []}
    for p0 in (2e5, 3e5, 5e5):
        s = sf.run(_four_fin(p0))["steady"]
        for k, v in (("p0", p0), ("t0", 300.0), ("pe", 1e5), ("m_dot", s["m_dot"])):
            cols[k].append(v)
        for k, p in enumerate(s["cavity_pressures"]):
            cols[f"p{k + 1}"].append(p)
    cols["p2"][1] = float("nan")
    r = sf.calibrate(_four_fin(3e5), cols)
    assert r["fit"] == "gaps"
    assert r["sets"][0]["fit"]["values"] == pytest.approx([1e-4] * 4, rel=1e-12)
    f = sf.calibrate(case, data, samples=300, seed=3)["flutter"]
    assert f == cli_json("calibrate", "examples/calibration/rig.toml", "--data", "examples/calibration/rig.csv",
                         "--samples", "300", "--seed", "3")["flutter"]
    assert f["samples"] == 300 and f["interval95"][0] <= f["p_flutter"] <= f["interval95"][1]
    with pytest.raises(ValueError, match="cannot identify"):
        sf.calibrate(case, data, fit="cd-mu")
    with pytest.raises(ValueError, match="one value per point"):
        sf.calibrate(_four_fin(3e5), dict(cols, p1=cols["p1"][:2]))
    with pytest.raises(ValueError, match="fit = 'gap' is unknown"):
        sf.calibrate(case, data, fit="gap")


def _four_fin(p0):
    return {"gas": {"gamma": 1.4, "r_gas": 287.05}, "operating": {"p0": p0, "t0": 300.0, "pe": 1e5},
            "geometry": {"radius": 0.12, "pitch": 7.9e-3, "height": 5e-3, "gaps": [1e-4] * 4},
            "mode": {"frequency": 2450.0, "torsion_centre": 0.0, "nodal_diameters": [0]}}


def test_run_gives_the_one_decision_the_command_line_gives():
    # The paper seal with the structure's damping zeta_s = 0.002 on every
    # mode: stable net of it, though 15 of 21 modes are aerodynamically
    # unstable (README, One decision); the same dict as run --json's.
    text = (ROOT / "examples" / "paper-fig10.toml").read_text()
    damped = text.replace("amplitude = 1.0e-3", "amplitude = 1.0e-3\nmodal_inertia = 0.05\nstructural_damping = 0.002", 1)
    s = sf.run(damped)["stability"]
    assert (s["verdict"], s["criterion"], s["unstable_modes"], s["aerodynamically_unstable_modes"]) == ("stable", "net", 0, 15)
    assert s["least_stable"]["nd"] == 6
    assert sf.run(ROOT / "examples" / "paper-fig10.toml")["stability"] == cli_json("run", "examples/paper-fig10.toml")["stability"]
    # With a [sweep] the decision carries the operating line, in Python too.
    sweep = sf.run(ROOT / "examples" / "sweep.toml")["stability"]
    assert sweep == cli_json("run", "examples/sweep.toml")["stability"] and sweep["operating_line"]["points"] > 1
    # The levers come with it, each with its number: on the paper seal the
    # swirl change that stabilises every mode, and the one-sided slopes of
    # W per rad^2 in the torsion centre (+21.2 J/rad^2 per mm) and the gap.
    levers = {l["kind"]: l for l in sf.run(ROOT / "examples" / "paper-fig10.toml")["stability"]["levers"]}
    assert set(levers) == {"swirl", "torsion_centre", "clearance"}
    assert abs(levers["torsion_centre"]["value"] - 21.204) < 1e-2 and levers["torsion_centre"]["unit"] == "J/rad^2 per mm"
    assert levers["clearance"]["value"] < 0 and "opening the clearances adds margin" in levers["clearance"]["text"]
