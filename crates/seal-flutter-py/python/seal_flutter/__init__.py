"""seal_flutter: labyrinth-seal flutter prediction from Python.

The higher-order conceptual model of labyrinth-seal flutter (Corral, Greco
and Vega), its Corral-Vega and isothermal limits, the cavity swirl (Doppler
shift) and the dimensional case files of the ``seal-flutter`` command line,
computed by the same Rust code. The theory manual is ``docs/theory.md`` of
the seal-flutter repository; every section number below refers to it.

Functions (SI units; non-dimensional groups as in the theory manual, §2):

- :func:`flow` -- the two-fin steady state and h' (§1).
- :func:`point` -- the closed forms p^_c, p^_s and W~, broadcast like a ufunc (§4, §9).
- :func:`critical`, :func:`critical_zero_nd` -- the stability limits (§5).
- :func:`run` -- a whole case (path, TOML text or dict), the ``run --json`` document.
- :func:`map` -- a W~ stability map over (e h', St) as a 2-D array.
- :func:`effective_gaps` -- effective gaps, C_d, carry-over and kappa from the drawing (§13).

Every invalid input raises ``ValueError`` with the command line's one-line
message, naming the argument and its valid range. The numerical work runs
with the GIL released, in parallel for large arrays.
"""

from __future__ import annotations

import json as _json
import re as _re
import numbers as _numbers
import os as _os
import warnings as _warnings
import typing as _t

import numpy as _np

from . import _core

__all__ = [
    "flow",
    "point",
    "critical",
    "critical_zero_nd",
    "run",
    "report",
    "map",
    "effective_gaps",
    "calibrate",
    "MODELS",
    "ModelRangeWarning",
]

#: The model names :func:`point`, :func:`critical` and :func:`map` accept.
MODELS = ("ho", "published", "cv", "isothermal")

class ModelRangeWarning(UserWarning):
    """An input outside the range a model or correlation was fitted or
    derived for, but inside the limits where it still means something (for
    example the Laby3 C_d polynomial beyond w/c = 0.1..5): the result is
    computed and extrapolated. ``str(w)`` is the command line's warning."""


#: |M_s| above this is outside the low-Mach cavity model: :func:`point` warns.
SWIRL_WARN_MACH = 0.3


def _r(x: _t.Any) -> str:
    """``repr(x)`` on one line (a message is always one line), NaN spelled
    out as the command line spells it."""
    return _re.sub(r"\bnan\b", "not-a-number", " ".join(repr(x).split()))


def _model(model: _t.Any) -> str:
    """The model name, exactly as the command line spells it."""
    if not isinstance(model, str) or model not in MODELS:
        raise ValueError(f"model = {_r(model)} is unknown: expected one of {', '.join(MODELS)} (lower case)")
    return model


def _float_array(name: str, value: _t.Any) -> _np.ndarray:
    """``value`` as a float64 array; ints and bools are promoted, anything
    else (complex, strings, objects) is refused with ValueError."""
    arr = _np.asarray(value)
    if arr.dtype.kind not in "biuf":
        raise ValueError(f"{name}: expected real numbers, got an array of dtype {arr.dtype}")
    return arr.astype(_np.float64, copy=False)


def _range(name: str, value: _t.Any) -> tuple:
    """A (A, B) range of exactly two finite real numbers with A < B."""
    try:
        a, b = (float(x) for x in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {_r(value)} is not a range: expected (A, B), two finite numbers with A < B") from None
    if not (_np.isfinite(a) and _np.isfinite(b) and a < b):
        raise ValueError(f"{name} = {_r(value)} is not a range: expected (A, B), two finite numbers with A < B")
    return a, b


def _count(name: str, value: _t.Any, low: int, high: int) -> int:
    """An integer from ``low`` to ``high`` (no floats, no bools)."""
    if isinstance(value, bool) or not isinstance(value, _numbers.Integral) or not low <= int(value) <= high:
        raise ValueError(f"{name} = {_r(value)} is out of range: must be an integer from {low} to {high}")
    return int(value)


def _jsonable(x: _t.Any) -> _t.Any:
    """numpy scalars and arrays in a dict case as plain Python numbers and lists."""
    if isinstance(x, _np.generic):
        return x.item()
    if isinstance(x, _np.ndarray):
        return x.tolist()
    raise TypeError(f"case: {type(x).__name__} is not a number, string, list or dict")


def _scalar_or_array(x: _np.ndarray, shape: tuple) -> _t.Union[float, bool, _np.ndarray]:
    if shape == ():
        return x.reshape(()).item()
    return x.reshape(shape)


def flow(pi_t: _t.Any, gamma: float = 1.4, area_ratio: float = 1.0) -> _t.Dict[str, _t.Any]:
    """Steady state of a two-fin straight labyrinth seal (theory manual §1).

    Parameters
    ----------
    pi_t : float or array_like
        Pressure ratio P0/pe across the seal (> 1), dimensionless.
    gamma : float
        Heat-capacity ratio, 1 + 1e-6 to 10 (1.4 for air).
    area_ratio : float
        Effective exit over inlet gap A2/A1 = (Cd H)_2 / (Cd H)_1, 1e-4 to 1e4.

    Returns
    -------
    dict
        ``pi_s`` (P0/pc), ``pi_c`` (pc/pe), ``h_prime`` (Eq. 17),
        ``g_inlet``, ``g_exit`` (log-slopes of the orifice function),
        ``inlet_choked``, ``exit_choked``: floats and bools for a scalar
        ``pi_t``, arrays of its shape otherwise.

    Examples
    --------
    >>> round(flow(2.0)["h_prime"], 5)
    2.87191
    """
    arr = _float_array("pi_t", pi_t)
    cols = _core.flow(_np.ascontiguousarray(arr.ravel()), float(gamma), float(area_ratio))
    keys = ("pi_s", "pi_c", "h_prime", "g_inlet", "g_exit", "inlet_choked", "exit_choked")
    return {k: _scalar_or_array(c, arr.shape) for k, c in zip(keys, cols)}


def _outer_grid(arrays, shape):
    """(rows, cols, st_rows) when Omega, h', gamma and M_s are scalars and St
    and e h' span the two axes of a 2-D grid (``st[None, :]`` with
    ``eh[:, None]``, or the transpose): the fast path of :func:`point`."""
    omega, st, eh, h, g, m = arrays
    if len(shape) != 2 or any(a.size != 1 for a in (omega, h, g, m)):
        return None
    rows_n, cols_n = shape

    def axis(a):
        s = a.shape if a.ndim == 2 else (1,) + a.shape if a.ndim == 1 else None
        if s == (rows_n, 1) and rows_n > 1:
            return "rows"
        if s == (1, cols_n) and cols_n > 1:
            return "cols"
        return None

    # C-contiguous and aligned (a view into a bytes buffer at an odd offset
    # is contiguous but not aligned): copied only when not already so.
    def flat(a):
        return _np.require(a.ravel(), dtype=_np.float64, requirements=["C", "A"])

    ax_st, ax_eh = axis(st), axis(eh)
    if ax_st == "cols" and ax_eh == "rows":
        return flat(eh), flat(st), False
    if ax_st == "rows" and ax_eh == "cols":
        return flat(st), flat(eh), True
    return None


#: The outputs of :func:`point`, in the order of ``out=``.
_POINT_OUTPUTS = ("p_hat_c", "p_hat_s", "w_tilde")


def point(
    omega: _t.Any,
    st: _t.Any,
    eh: _t.Any,
    h_prime: _t.Any,
    gamma: _t.Any = 1.4,
    model: str = "ho",
    swirl_mach: _t.Any = 0.0,
    out: _t.Optional[tuple] = None,
    outputs: _t.Sequence[str] = _POINT_OUTPUTS,
) -> _t.Dict[str, _t.Any]:
    """The closed-form cavity pressure and work per cycle (theory manual §4, §5, §9).

    Every numeric argument broadcasts against the others like a NumPy ufunc.

    Parameters
    ----------
    omega : array_like
        Omega, the cavity discharge time times omega (Eq. 14), > 0.
    st : array_like
        Strouhal number St = omega R / (ND a_c), signed like the nodal
        diameter (nonzero); ``numpy.inf`` for ND 0.
    eh : array_like
        The non-dimensional torsion centre e h' = gamma h' F_v / F_a, finite.
    h_prime : array_like
        h' (Eq. 17), >= 1.
    gamma : array_like
        Heat-capacity ratio, 1 + 1e-6 to 10.
    model : str
        ``"ho"`` (higher order, exact), ``"published"`` (Eq. 29 as printed),
        ``"cv"`` (isentropic Corral-Vega) or ``"isothermal"``.
    swirl_mach : array_like
        Cavity swirl Mach number M_s = U/a_c relative to the vibrating part;
        the Doppler ratio is omega_f/omega = 1 - M_s/St (§9). |M_s| < 10;
        above 0.3 (outside the low-Mach model) a warning is issued.
    out : tuple of float64 arrays, optional
        Arrays of the broadcast shape to write the outputs into, one per
        entry of ``outputs`` and in its order, like a ufunc's ``out=``: any
        writable float64 array or view (strided, transposed, unaligned).
        C-contiguous aligned arrays are written in place, so repeated sweeps
        allocate nothing; other views are written through a temporary copy.
        A tuple even for one output; no two may share memory, and two calls
        running at once (threads) may not share one.
    outputs : sequence of str
        Which of ``"p_hat_c"``, ``"p_hat_s"``, ``"w_tilde"`` to compute and
        return (default all three). A stability map needs only
        ``("w_tilde",)``: on a St x e h' grid that writes a third of the
        memory.

    Returns
    -------
    dict
        The requested ``outputs``: ``p_hat_c`` (out of phase), ``p_hat_s``
        (in phase; None for ``"published"``, which gives none, and an error
        if asked for by name) and
        ``w_tilde`` = sign(e h') p^_c (Eq. 33; > 0 unstable): float64 arrays
        of the broadcast shape (floats for all-scalar input).

    Examples
    --------
    >>> r = point(0.1, 1.0, -0.2, 2.5)
    >>> round(r["p_hat_c"], 5)
    -0.00764
    """
    outputs_given = outputs is not _POINT_OUTPUTS
    if isinstance(outputs, str):
        outputs = (outputs,)
    outputs = tuple(outputs)
    if not outputs or len(set(outputs)) != len(outputs) or any(o not in _POINT_OUTPUTS for o in outputs):
        raise ValueError(
            f"outputs = {_r(outputs)} is out of range: must be distinct names among {', '.join(_POINT_OUTPUTS)}"
        )
    model = _model(model)
    if model == "published" and "p_hat_s" in outputs:
        if outputs_given:
            raise ValueError('outputs: "published" (Eq. 29 as printed) gives no p_hat_s: ask for p_hat_c or w_tilde')
        outputs = tuple(o for o in outputs if o != "p_hat_s")
    names = ("omega", "st", "eh", "h_prime", "gamma", "swirl_mach")
    arrays = [_float_array(n, v) for n, v in zip(names, (omega, st, eh, h_prime, gamma, swirl_mach))]
    try:
        b = _np.broadcast_arrays(*arrays)
    except ValueError as e:
        raise ValueError(f"point: the arguments do not broadcast together: {e}") from None
    shape = b[0].shape
    m_s = arrays[5]
    if m_s.size and _np.all(_np.isfinite(m_s)) and SWIRL_WARN_MACH < _np.max(_np.abs(m_s)) < 10.0:
        _warnings.warn(
            f"swirl_mach up to {float(_np.max(_np.abs(m_s))):.3g} exceeds {SWIRL_WARN_MACH}: outside the low-Mach cavity model",
            stacklevel=2,
        )
    if isinstance(out, _np.ndarray):
        raise ValueError(
            f"out: expected a tuple of {len(outputs)} arrays, one per output ({', '.join(outputs)}), "
            "not a single array: write out=(a,) for one output"
        )
    if out is not None:
        out = tuple(out)
        for i in range(len(out)):
            for j in range(i):
                if isinstance(out[i], _np.ndarray) and isinstance(out[j], _np.ndarray) and _np.shares_memory(out[i], out[j]):
                    raise ValueError(f"out: arrays {j + 1} and {i + 1} share memory: give one distinct array per output")
        if len(out) != len(outputs) or any(
            not isinstance(o, _np.ndarray) or o.dtype != _np.float64 or o.shape != shape for o in out
        ):
            raise ValueError(f"out: expected {len(outputs)} float64 arrays of shape {shape}, one per output")
        for i, o in enumerate(out):
            if not o.flags.writeable:
                raise ValueError(f"out: array {i + 1} is read-only: give writable float64 arrays")
    outer = _outer_grid(arrays, shape)
    if outer is not None:
        rows, cols, st_rows = outer
        scalars = tuple(float(arrays[i].reshape(-1)[0]) for i in (0, 3, 4, 5))
        # Into the caller's arrays where they are C-contiguous and aligned, as
        # a ufunc's out= takes any writable view otherwise: then into new
        # ones, copied into the caller's (written whole: no zeroing).
        given = dict(zip(outputs, out)) if out is not None else {o: _np.empty(shape) for o in outputs}
        direct = {
            o: a if a.flags.c_contiguous and a.flags.aligned else _np.empty(shape) for o, a in given.items()
        }
        try:
            _core.point_outer_into(rows, cols, st_rows, scalars, str(model), *(direct.get(o) for o in _POINT_OUTPUTS))
        except Exception as e:  # numpy's borrow checker: another thread writes into the same array
            if "borrow" in str(e):
                raise ValueError(
                    "out: an array is being written by another call at the same time: give each concurrent call its own out= arrays"
                ) from None
            raise
        for o, a in given.items():
            if direct[o] is not a:
                a[...] = direct[o]
        return given if out is not None else _with_none(given, model, outputs_given)
    # The broadcast views are read in place (through their strides): no copies.
    got = dict(zip(_POINT_OUTPUTS, _core.point(*b, str(model))))
    if out is not None:
        for o, v in zip(out, outputs):
            o[...] = got[v].reshape(shape)
        return _with_none(dict(zip(outputs, out)), model, outputs_given)
    return _with_none({o: _scalar_or_array(got[o], shape) for o in outputs}, model, outputs_given)


def _with_none(result: dict, model: str, outputs_given: bool) -> dict:
    """The printed Eq. 29 has no in-phase part: its p_hat_s is None (by default)."""
    if model == "published" and not outputs_given:
        result["p_hat_s"] = None
    return result


def critical(
    eh: float,
    h_prime: float,
    omega: _t.Optional[float] = None,
    k: _t.Optional[float] = None,
    gamma: float = 1.4,
    model: str = "ho",
) -> _t.List[float]:
    """Every critical Strouhal number, where W~ changes sign (theory manual §5).

    Give exactly one of ``omega`` (Omega fixed: the explicit St_c) or ``k``
    (k = Omega/St fixed, a real seal at one ND, Eq. 37: every root, found
    exactly as the positive roots of a quadratic in St^2).

    Returns
    -------
    list of float
        The critical St, ascending.

    Examples
    --------
    >>> [round(s, 3) for s in critical(-0.75, 2.5, omega=10.0)]
    [2.449]
    """
    return list(_core.critical(float(eh), float(h_prime), omega, k, float(gamma), _model(model)))


def critical_zero_nd(omega: float, h_prime: float, gamma: float = 1.4, model: str = "ho") -> float:
    """The ND 0 critical e h' at Omega: seals with e h' < 0 are unstable for
    this value < e h' < 0 (theory manual §5)."""
    return float(_core.critical_zero_nd(float(omega), float(h_prime), float(gamma), _model(model)))


def run(
    case: _t.Union[str, "_os.PathLike[str]", _t.Dict[str, _t.Any], None] = None,
    samples: _t.Optional[int] = None,
    seed: int = 0,
) -> _t.Dict[str, _t.Any]:
    """Evaluate a whole case: the document ``seal-flutter run --json`` prints.

    Any case the command line reads: two or N fins, a stepped seal
    (``geometry.tip_radii``) with rigid motions (``mode.torsion_centre_radius``,
    ``modes[i].motion``; docs/theory.md section 14), the drawing, swirl,
    honeycomb lands (``honeycomb``: cell depth and open fraction;
    docs/theory.md section 15).

    Parameters
    ----------
    case : path, str, dict or None
        A path to a case file (TOML, or JSON by extension), the TOML text of
        a case, a dict with the case's sections (``{"operating": {...},
        "geometry": {...}, "mode": {...}}``), or None for the embedded default
        case (the paper's Fig. 10 seal).

        A relative path is taken from the current directory.
    samples : int, optional
        Also run the Monte Carlo of the case's ``[uncertainty]`` section with
        this many samples (``seal-flutter run --samples N``).
    seed : int
        The Monte Carlo's seed (the same seed gives the same numbers).

    Returns
    -------
    dict
        ``stability`` (the one decision every output tells: ``verdict``,
        ``criterion`` (``aerodynamic`` or ``net`` of the structure's
        damping), ``measure``, ``least_stable``, ``unstable_modes``,
        ``aerodynamically_unstable_modes``, ``nearest_swirl_flip``,
        ``range_edge``, ``advisory``), ``steady``, ``modes`` (per mode: ``nd``, ``frequency`` in Hz,
        ``work_per_cycle`` in J, ``verdict``, ``damping_ratio``, ``doppler``,
        ``critical_swirl`` in m/s, ...), ``model`` and ``warnings``; with a
        ``[sweep]`` section ``sweep`` (a point that failed carries its
        ``error``), with ``samples`` ``uncertainty``, as ``run --json``.
    """
    if samples is not None:
        samples = _count("samples", samples, 1, 10**9)
    seed = _count("seed", seed, 0, 2**64 - 1)
    return _json.loads(_core.run(*_case_args(case), samples, seed))


def _case_args(case):
    """(text, name, path) of a case as :func:`run` and :func:`report` take it."""
    if case is None:
        return None, "embedded default", None
    if isinstance(case, dict):
        return _json.dumps(case, default=_jsonable), "case.json", None
    if isinstance(case, _os.PathLike) or (isinstance(case, str) and "\n" not in case and "=" not in case):
        path = _os.fspath(case)
        if not _os.path.isabs(path) and not _os.path.exists(path):
            raise ValueError(
                f"cannot read case file '{path}': not found relative to the current directory '{_os.getcwd()}' "
                "(relative paths are taken from there; give an absolute path or TOML text)"
            )
        return None, str(case), path
    if isinstance(case, str):
        return case, "case.toml", None
    raise ValueError(f"case: expected a path, TOML text or a dict, got {type(case).__name__}")


def report(
    case: _t.Union[str, "_os.PathLike[str]", _t.Dict[str, _t.Any], None],
    path: _t.Union[str, "_os.PathLike[str]"],
    samples: _t.Optional[int] = None,
    seed: int = 0,
) -> None:
    """Write the design-review report of a case: ``seal-flutter run CASE --report PATH``.

    One self-contained HTML file (inline figures and style, no script, nothing
    fetched; the same input gives the same bytes): the verdict, the inputs
    with units, the steady state per fin and cavity, the per-mode table (W in
    J, the damping ratio and logarithmic decrement, the verdict), the figures
    the case supports and the provenance (version, model, the case's SHA-256).

    Parameters
    ----------
    case : path, str, dict or None
        As for :func:`run`.
    path : path
        The HTML file to write. An existing file is replaced atomically (never
        left half-written); it may not be the case file itself.
    samples, seed : int, optional
        Also run the Monte Carlo of the case's ``[uncertainty]`` section and
        draw P(unstable) per mode and the tornado.
    """
    if samples is not None:
        samples = _count("samples", samples, 1, 10**9)
    seed = _count("seed", seed, 0, 2**64 - 1)
    text, name, case_path = _case_args(case)
    _core.report(text, name, case_path, _os.fspath(path), samples, seed)


def map(
    h_prime: float,
    eh_range: tuple = (-2.0, 1.0),
    st_range: tuple = (0.1, 10.0),
    n: int = 200,
    omega: _t.Optional[float] = None,
    k: _t.Optional[float] = None,
    gamma: float = 1.4,
    model: str = "ho",
) -> _np.ndarray:
    """A stability map: W~ on an (e h', St) grid, as ``seal-flutter map`` streams it.

    Rows are e h' (``n`` values, linearly spaced over ``eh_range``), columns
    St (``n`` values, log-spaced over ``st_range``): the axes are
    ``numpy.linspace(*eh_range, n)`` and ``numpy.geomspace(*st_range, n)``.
    Give exactly one of ``omega`` (fixed) or ``k`` (Omega = k St). ``n`` is
    an integer from 2 to 100000 (n * n at most 1e8); each range is (A, B)
    with A < B, St within 1e-6..1e6, e h' within +-1e12.

    Returns
    -------
    numpy.ndarray
        float64, shape (n, n); W~ > 0 is unstable.
    """
    n = _count("n", n, 2, 100_000)
    eh_range = _range("eh_range", eh_range)
    st_range = _range("st_range", st_range)
    return _core.map(eh_range, st_range, n, n, float(h_prime), float(gamma), _model(model), omega, k)


def effective_gaps(
    clearances: _t.Any,
    tip_widths: _t.Any,
    pitch: float,
    model: str = "laby3",
    cd: _t.Any = None,
    carry_over: str = "vermes",
) -> _t.Dict[str, _np.ndarray]:
    """Effective gaps from the drawing (theory manual §13): H = C_d mu c.

    Parameters
    ----------
    clearances : array_like
        Geometric radial clearance of every fin, m (fin 1 on the high-pressure side).
    tip_widths : float or array_like
        Fin tip width, m: one value for every fin, or one per fin.
    pitch : float
        Fin pitch L, m.
    model : str
        ``"laby3"`` (the Laby3 C_d polynomial in w/c) or ``"constant"`` (give ``cd``).
    cd : float or array_like, optional
        The discharge coefficient(s) of ``model="constant"``.
    carry_over : str
        ``"vermes"`` (fins 2..N; the default) or ``"none"`` (interlocking fins).

    Returns
    -------
    dict
        float64 arrays, one value per fin: ``cd``, ``carry_over_factor`` (mu),
        ``kappa`` (d ln H/d ln c), ``effective_gap`` (m) and
        ``gap_sensitivity`` (dH/dc = kappa C_d mu).

    Raises
    ------
    ValueError
        Fewer than 2 fins, a list that is not 1-D or not one per fin, or a
        fin where the Laby3 correlation means nothing (C_d outside (0, 1] or
        kappa <= 0, from w/c of about 8): the message names the fin and its w/c.

    Warns
    -----
    ModelRangeWarning
        Fins whose w/c lies outside 0.1..5, where the Laby3 polynomial was
        fitted (the values are extrapolated).

    Examples
    --------
    >>> g = effective_gaps([0.3e-3, 0.3e-3, 0.25e-3, 0.3e-3], 0.15e-3, 3.175e-3)
    >>> [round(k, 6) for k in g["kappa"]]
    [1.008012, 1.290161, 1.24532, 1.290161]
    """
    c = _float_array("clearances", clearances)
    if c.ndim != 1 or c.size < 2:
        raise ValueError(
            f"clearances: expected a 1-D list of at least 2 fins' clearances (m), got shape {c.shape}"
        )
    n = c.size

    def per_fin(name: str, value: _t.Any) -> _np.ndarray:
        # One value for every fin (a scalar), or exactly one per fin.
        v = _float_array(name, value)
        if v.ndim == 0:
            return _np.full(n, float(v))
        if v.ndim != 1 or v.size != n:
            raise ValueError(
                f"{name}: expected one number for every fin or a 1-D list of {n} (one per fin), got shape {v.shape}"
            )
        return v

    w = per_fin("tip_widths", tip_widths)
    if cd is not None:
        cd = [float(x) for x in per_fin("cd", cd)]
    *cols, warning = _core.effective_gaps(
        [float(x) for x in c], [float(x) for x in w], float(pitch), str(model), cd, str(carry_over)
    )
    if warning is not None:
        _warnings.warn(ModelRangeWarning(warning), stacklevel=2)
    keys = ("cd", "carry_over_factor", "kappa", "effective_gap", "gap_sensitivity")
    return {k: _np.asarray(v, dtype=_np.float64) for k, v in zip(keys, cols)}


def calibrate(
    case: _t.Union[str, "_os.PathLike[str]", _t.Dict[str, _t.Any], None],
    data: _t.Union[str, "_os.PathLike[str]", _t.Dict[str, _t.Any]],
    fit: _t.Optional[str] = None,
    carry_over: _t.Optional[str] = None,
    samples: _t.Optional[int] = None,
    seed: int = 0,
) -> _t.Dict[str, _t.Any]:
    """Calibrate a case to measured cavity pressures and leakage:
    ``seal-flutter calibrate CASE --data DATA --json`` (docs/theory.md
    section 16).

    Parameters
    ----------
    case : path, str, dict or None
        As for :func:`run`.
    data : path, str or dict
        The measured points: a CSV file, its text, or a dict of columns
        (``{"p0": [...], "t0": [...], "pe": [...], "m_dot": [...],
        "p1": [...], ...}``, NaN or None for a measurement not made), in SI
        units: Pa, K, kg/s, and optionally ``set``, ``c1`` ... (m),
        ``sd_m_dot``, ``sd_p1`` ....
    fit : str, optional
        ``"gaps"``, ``"cd"``, ``"laby3-scale"`` or ``"cd-mu"``; by default
        what the case gives (effective gaps, or its ``[discharge]`` model).
    carry_over : str, optional
        ``"vermes"`` or ``"none"`` for the drawing's fits; the case's by default.
    samples, seed : int, optional
        Also draw this many samples of the fitted parameters from their
        covariance and give ``flutter``: P(any mode unstable) of the
        calibrated case with its 95 % Wilson interval, and per mode.

    Returns
    -------
    dict
        As ``calibrate --json``: ``fit``, ``sets`` (each with ``fit``:
        ``names``, ``values``, ``std_errors`` and ``correlation`` as NumPy
        arrays, ``residuals``, ``residual_norm``, ``condition``),
        ``reference`` (the set the calibrated case takes), ``kappa`` and
        ``kappa_std_errors`` (NumPy arrays per fin, NaN where not known),
        ``kappa_source``, ``before`` and ``after`` (the least stable mode),
        ``warnings``, and ``calibrated_case`` (the calibrated case file's text).
    """
    text, name, path = _case_args(case)
    if isinstance(data, dict):
        columns = list(data)
        lengths = {c: len(data[c]) for c in columns}
        if len(set(lengths.values())) > 1:
            raise ValueError(f"data: every column needs one value per point, got lengths {lengths}")
        rows = zip(*(data[c] for c in columns))
        cell = lambda v: v if isinstance(v, str) else "" if v is None or v != v else repr(float(v))
        csv = ",".join(columns) + "\n" + "\n".join(",".join(cell(v) for v in r) for r in rows) + "\n"
        data_text, data_name = csv, "data (dict)"
    elif isinstance(data, _os.PathLike) or (isinstance(data, str) and "\n" not in data):
        data_name = _os.fspath(data)
        try:
            with open(data_name, encoding="utf-8") as f:
                data_text = f.read()
        except OSError as e:
            raise ValueError(f"data '{data_name}' cannot be read: {e}") from None
    elif isinstance(data, str):
        data_text, data_name = data, "data (text)"
    else:
        raise ValueError(f"data: expected a path, CSV text or a dict of columns, got {type(data).__name__}")
    if samples is not None:
        samples = _count("samples", samples, 1, 10**9)
    seed = _count("seed", seed, 0, 2**64 - 1)
    doc = _json.loads(_core.calibrate(text, name, path, data_text, data_name, fit, carry_over, samples, seed))
    for s in doc["sets"]:
        f = s["fit"]
        for key in ("values", "std_errors", "correlation"):
            if f.get(key) is not None:
                f[key] = _np.asarray(f[key], dtype=float)
    for key in ("kappa", "kappa_std_errors"):
        doc[key] = _np.asarray([_np.nan if v is None else v for v in doc[key]], dtype=float)
    return doc
