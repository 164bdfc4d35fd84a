#!/usr/bin/env python3
"""Independent reference values for crates/seal-flow/tests/reference.rs
(and the N-fin work of crates/seal-flutter/tests/features.rs, the stepped
seals of crates/seal-linear/tests/stepped.rs and their swirl estimate).

Written from docs/theory.md (sections 1, 7-9 and 14) alone, in plain Python
floats with bisection (no code shared with the Rust crates), as SciPy keeps
its mpmath generators beside the values they produce. Run it and paste the
printed table into reference.rs when the physics changes:

    python3 crates/seal-flow/tests/reference/generate.py
"""
import math


def orifice_f(pi, g):
    """Eq. 3: f = pi^-(g+1)/(2g) sqrt(2g/(g-1) (pi^((g-1)/g) - 1)), capped when choked."""
    pi_star = ((g + 1) / 2) ** (g / (g - 1))
    pi = min(pi, pi_star)
    return pi ** (-(g + 1) / (2 * g)) * math.sqrt(2 * g / (g - 1) * (pi ** ((g - 1) / g) - 1))


def orifice_g(pi, g):
    """The log-slope d ln f / d ln pi; 0 when choked."""
    pi_star = ((g + 1) / 2) ** (g / (g - 1))
    if pi >= pi_star:
        return 0.0
    x = pi ** ((g - 1) / g)
    return -(g + 1) / (2 * g) + (g - 1) / (2 * g) * x / (x - 1)


def bisect(fun, lo, hi, n=300):
    flo = fun(lo)
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        fm = fun(mid)
        if (fm < 0) == (flo < 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def two_fin(pi_t, area_ratio, g):
    """Mass balance pi_s f(pi_s) = A f(pi_t/pi_s); h' = 1 + g(pi_s) + g(pi_c)."""
    pi_s = bisect(lambda s: s * orifice_f(s, g) - area_ratio * orifice_f(pi_t / s, g), 1.0 + 1e-15, pi_t - 1e-15)
    pi_c = pi_t / pi_s
    return pi_s, pi_c, 1 + orifice_g(pi_s, g) + orifice_g(pi_c, g)


def multi_fin(pi_t, gaps, g):
    """N fins (theory manual section 8): one mass flow m through every fin
    (m = H f(p_up/p_dn) p_up per sqrt(R T0), pressures per supply pressure).
    Marching from the supply with the unchoked branch of each fin, the end
    pressure falls as m grows until some fin cannot pass m: bisection on m
    finds the flow that ends at 1/pi_t, or the capacity of the fin that
    chokes. Downstream of a choked fin the pressures come from marching
    back from the exit (each fin's upstream pressure for the flow m)."""
    pi_star = ((g + 1) / 2) ** (g / (g - 1))
    f_e = orifice_f(pi_star, g)
    pe = 1.0 / pi_t

    def forward(m):
        p, out = 1.0, []
        for j, h in enumerate(gaps):
            if m > h * p * f_e:
                return None, j, out
            p = bisect(lambda q: h * p * orifice_f(p / q, g) - m, p / pi_star, p)
            out.append(p)
        return p, None, out

    lo, hi = 0.0, gaps[0] * f_e
    for _ in range(200):
        m = 0.5 * (lo + hi)
        p_end, _, _ = forward(m)
        if p_end is None or p_end < pe:
            hi = m
        else:
            lo = m
    m = lo
    p_end, _, cav = forward(m)
    _, choked, _ = forward(hi)
    if choked is not None and choked < len(gaps) - 1:
        # Fins after the choked one, marched back from the exit.
        back, q = [], pe
        for h in reversed(gaps[choked + 1:]):
            q = bisect(lambda u: h * u * orifice_f(u / q, g) - m, q * (1 + 1e-15), q * pi_star * 1e3)
            back.append(q)
        cav = cav[:choked] + list(reversed(back))
    else:
        cav = cav[:-1]
    return m, cav


def solve(a, b):
    """Dense complex Gaussian elimination with partial pivoting."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[piv] = m[piv], m[c]
        for r in range(c + 1, n):
            f = m[r][c] / m[c][c]
            for k in range(c, n + 1):
                m[r][k] -= f * m[c][k]
    x = [0j] * n
    for r in reversed(range(n)):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


def cavity_rows(rows, rhs, k, nc, gj, g, om, d, sig, forcing, exchange=None, exit_temperature=False, barotropy="ho"):
    """Adds cavity k's HO rows (theory manual sections 8-10) to the dense
    system: mass, energy and the momentum row divided by Omega_k, with the
    Doppler ratio d (1 without swirl) and the right side `forcing`. With
    `exchange` (section 7's through-flow momentum) the momentum row gains
    -i/(g om) V_k and, from the jet of cavity k-1, +i/(g om) times
    `exchange` (the angular-momentum factor Rbar_{k-1}/Rbar_k of section 14)
    times V_{k-1}. With `exit_temperature` (section 7) every fin's flow
    perturbation gains -(P - Rh)/2 of the cavity upstream of it (none for
    the supply): cavity k's outflow through fin k+1 minus its inflow
    through fin k. `barotropy`: "ho" (the energy equation, with the inflow's
    temperature perturbation from upstream), "cv" (P = g Rh) or
    "isothermal" (P = Rh)."""
    P, R, V = 3 * k, 3 * k + 1, 3 * k + 2
    if exit_temperature:
        rows[P][P] -= 0.5
        rows[P][R] += 0.5
        if k > 0:
            rows[P][3 * (k - 1)] += 0.5
            rows[P][3 * (k - 1) + 1] -= 0.5
    # mass
    rows[P][R] += 1j * g * om * d
    rows[P][V] += 1j * om * sig
    rows[P][P] += gj[k] + 1 + gj[k + 1]
    if k > 0:
        rows[P][3 * (k - 1)] -= 1 + gj[k]
    if k < nc - 1:
        rows[P][3 * (k + 1)] -= gj[k + 1]
    rhs[P] = forcing
    # energy
    if barotropy == "ho":
        rows[R][P] += 1 + 1j * om * d
        rows[R][R] -= 1 + 1j * g * om * d
        if k > 0:
            rows[R][3 * (k - 1)] -= 1
            rows[R][3 * (k - 1) + 1] += 1
    else:
        rows[R][P] += 1
        rows[R][R] -= g if barotropy == "cv" else 1
    # momentum
    rows[V][P] += sig
    rows[V][V] += d
    if exchange is not None:
        rows[V][V] -= 1j / (g * om)
        if k > 0:
            rows[V][3 * (k - 1) + 2] += 1j / (g * om) * exchange


def n_fin_work(p0, pe, t0, g, rg, radius, pitch, heights, gaps, freq, nd, r, amp, exit_temperature=False,
               exchange=False, barotropy="ho"):
    """The N-fin linear work per cycle (theory manual section 8; HO unless
    `barotropy`, section 7's options on request): the 3(N-1) rows in
    (P_k, Rh_k, V_k) per cavity, normalised by each cavity's own p_k and
    rho_k, solved densely; W = sum pi S (r - xi_k) p_k amp^2 Im P_k."""
    n = len(gaps)
    m_scaled, pc = multi_fin(p0 / pe, gaps, g)
    p = [1.0] + pc + [pe / p0]
    ratios = [p[j] / p[j + 1] for j in range(n)]
    gj = [orifice_g(x, g) for x in ratios]
    m_dot = m_scaled * p0 / math.sqrt(rg * t0)            # kg/(s m)
    w = 2 * math.pi * freq
    a_c = math.sqrt(g * rg * t0)
    sigma = nd * a_c / (w * radius)
    xi = [(j - (n - 1) / 2) * pitch for j in range(n)]
    xbar = [(xi[k] + xi[k + 1]) / 2 for k in range(n - 1)]
    a_t = [(r - xi[j]) / gaps[j] for j in range(n)]
    nc = n - 1
    rows = [[0j] * (3 * nc) for _ in range(3 * nc)]
    rhs = [0j] * (3 * nc)
    for k in range(nc):
        pk = p[k + 1] * p0
        rho = pk / (rg * t0)
        vol = heights[k] * pitch
        om = w * rho * vol / (g * m_dot)
        fv = (r - xbar[k]) / heights[k]
        cavity_rows(rows, rhs, k, nc, gj, g, om, 1.0, sigma, a_t[k] - a_t[k + 1] - 1j * g * om * fv,
                    1.0 if exchange else None, exit_temperature, barotropy)
    x = solve(rows, rhs)
    surface = 2 * math.pi * radius * pitch
    return sum(math.pi * surface * (r - xbar[k]) * p[k + 1] * p0 * amp * amp * x[3 * k].imag for k in range(nc))


def stepped_work(p0, pe, t0, g, rg, radii, pitch, heights, gaps, freq, nd, motion, swirl, land_sign=1, normals=None,
                 exchange=None, cells=None):
    """A stepped labyrinth (theory manual section 14), in totals: fin j passes
    2 pi R_j H_j, cavity k holds 2 pi Rbar_k s_k L, sigma_k and the Doppler
    ratio at Rbar_k, W = sum 2 pi^2 Rbar_k p_k Im(P_k conj dA_k). The rigid
    motion (u_z, u_r, theta, z_c, r_c) gives dH_j = -u(tip_j).n_j and, by the
    chord rule, dA_k = -l_k u(m_k).n_k; r is measured toward the land
    (land_sign = -1 flips it for a land inside the tips). `exchange`: None
    (off), "angular" (section 14: the jet keeps its angular momentum) or
    "linear" (the upstream swirl as it is, for comparison). `cells`
    (section 15, honeycomb lands): (depths d_k, open fraction, polytropic
    index n, land speeds U_land_k), the cells' volume ratio
    phi_k = open d_k / s_k stored as rho'/rho = P/n at the land's frequency
    w - ND U_land/Rbar_k: the mass row gains i Omega_k (w_land/w) (g/n) phi_k P_k."""
    n = len(gaps)
    uz, ur, th, zc, rc = motion
    m_scaled, pc = multi_fin(p0 / pe, [radii[j] * gaps[j] for j in range(n)], g)
    p = [1.0] + pc + [pe / p0]
    gj = [orifice_g(p[j] / p[j + 1], g) for j in range(n)]
    m_tot = 2 * math.pi * m_scaled * p0 / math.sqrt(rg * t0)
    w = 2 * math.pi * freq
    a_c = math.sqrt(g * rg * t0)
    z = [(j - (n - 1) / 2) * pitch for j in range(n)]
    s = land_sign
    rr = [s * x for x in radii]

    def u(zz, r):
        return (uz - th * (r - s * rc), s * ur + th * (zz - zc))
    dh = []
    for j in range(n):
        nz, nr = (0.0, 1.0) if normals is None else (normals[j][0], s * normals[j][1])
        length = math.hypot(nz, nr)
        uu = u(z[j], rr[j])
        dh.append(-(uu[0] * nz + uu[1] * nr) / length)
    da = []
    for k in range(n - 1):
        dz, dr = z[k + 1] - z[k], rr[k + 1] - rr[k]
        um = u((z[k] + z[k + 1]) / 2, (rr[k] + rr[k + 1]) / 2)
        da.append(dr * um[0] - dz * um[1])
    nc = n - 1
    rows = [[0j] * (3 * nc) for _ in range(3 * nc)]
    rhs = [0j] * (3 * nc)
    for k in range(nc):
        rbar = (radii[k] + radii[k + 1]) / 2
        rho = p[k + 1] * p0 / (rg * t0)
        om = w * rho * 2 * math.pi * rbar * heights[k] * pitch / (g * m_tot)
        d = 1 - nd * swirl[k] / (w * rbar)
        sig = nd * a_c / (w * rbar)
        forcing = dh[k] / gaps[k] - dh[k + 1] / gaps[k + 1] - 1j * g * om * d * da[k] / (heights[k] * pitch)
        inflow = (radii[k - 1] + radii[k]) / 2 / rbar if k > 0 and exchange == "angular" else 1.0
        cavity_rows(rows, rhs, k, nc, gj, g, om, d, sig, forcing, inflow if exchange else None)
        if cells is not None:
            depths, open_fraction, n_poly, land = cells
            phi = open_fraction * depths[k] / heights[k]
            rows[3 * k][3 * k] += 1j * om * (1 - nd * land[k] / (w * rbar)) * (g / n_poly) * phi
    x = solve(rows, rhs)
    return sum(2 * math.pi ** 2 * (radii[k] + radii[k + 1]) / 2 * p[k + 1] * p0 * x[3 * k].imag * da[k] for k in range(nc))


def sutherland(t):
    return 1.458e-6 * t ** 1.5 / (t + 110.4)


def swirl(fins_on, inlet_ratio, viscosity=None):
    """docs/theory.md section 9: the Childs-Scharrer balance cavity by cavity
    for the five-fin reference seal, with the reference's m' and pressures."""
    m = 0.0642538
    p = [366051.3, 328115.5, 284194.9, 229475.5]
    r, L, b, c, w, t0, rg = 0.15, 7.9e-3, 5e-3, 1.2e-4, 1200.0, 300.0, 287.05
    a_r, a_s = {"rotor": ((2 * b + L) / L, 1.0), "stator": (1.0, (2 * b + L) / L),
                "interlocking": ((b + L) / L, (b + L) / L)}[fins_on]
    dh = 2 * (c + b) * L / (c + b + L)
    u_prev = inlet_ratio * w * r
    out = []
    for pk in p:
        rho = pk / (rg * t0)
        nu = (viscosity if viscosity is not None else sutherland(t0)) / rho

        def tau(u):
            return 0.0 if u == 0 else 0.5 * rho * 0.079 * (abs(u) * dh / nu) ** -0.25 * abs(u) * u

        def balance(u):
            return m * (u - u_prev) - L * (tau(w * r - u) * a_r - tau(u) * a_s)

        u = bisect(balance, -1000.0, 1000.0)
        out.append(u)
        u_prev = u
    return out


def stepped_swirl(fins_on, inlet_ratio, rotor_speed):
    """docs/theory.md sections 9 and 14: the swirl of the stepped reference
    seal (tip radii 0.120-0.126 m, gaps 0.1 mm, L = 7.9 mm, s = B = 5 mm,
    P0 = 3e5 Pa, pe = 1e5 Pa, T0 = 300 K), balancing the torque on each
    cavity in totals: m_tot (Rbar_k U_k - Rbar_{k-1} U_{k-1}) =
    2 pi Rbar_k^2 L (tau_r a_r - tau_s a_s), the swirl entering cavity 1
    inlet_ratio * rotor_speed * Rbar_1. The steady state is section 8's
    march with the gaps weighted by R_j/R (one total flow)."""
    radii, gap, L, b, p0, t0, rg = [0.120, 0.122, 0.124, 0.126], 1e-4, 7.9e-3, 5e-3, 3e5, 300.0, 287.05
    r = sum(radii) / len(radii)
    m, cav = multi_fin(3.0, [gap * rj / r for rj in radii], 1.4)
    m_tot = 2 * math.pi * r * m * p0 / math.sqrt(rg * t0)
    a_r, a_s = {"rotor": ((2 * b + L) / L, 1.0), "stator": (1.0, (2 * b + L) / L),
                "interlocking": ((b + L) / L, (b + L) / L)}[fins_on]
    dh = 2 * (gap + b) * L / (gap + b + L)
    rbar = [(radii[k] + radii[k + 1]) / 2 for k in range(len(cav))]
    momentum_in = rbar[0] * inlet_ratio * rotor_speed * rbar[0]
    out = []
    for k, pk in enumerate(cav):
        rho = pk * p0 / (rg * t0)
        nu = sutherland(t0) / rho

        def tau(u):
            return 0.0 if u == 0 else 0.5 * rho * 0.079 * (abs(u) * dh / nu) ** -0.25 * abs(u) * u

        def torque(u):
            wall = rotor_speed * rbar[k]
            return m_tot * (rbar[k] * u - momentum_in) - 2 * math.pi * rbar[k] ** 2 * L * (tau(wall - u) * a_r - tau(u) * a_s)

        u = bisect(torque, -1000.0, 1000.0)
        out.append(u)
        momentum_in = rbar[k] * u
    return [x * p0 for x in cav], m * p0 / math.sqrt(rg * t0), out


if __name__ == "__main__":
    for pi_t, ar, g in [(2.0, 0.5, 1.4), (2.0, 2.0, 1.4), (3.0, 1.0, 1.3), (1.5, 1.0, 5 / 3), (5.0, 0.8, 1.4), (1.05, 3.0, 1.1)]:
        s, c, h = two_fin(pi_t, ar, g)
        print(f"    ({pi_t!r}, {ar!r}, {g!r}, {s!r}, {c!r}, {h!r}),")
    for pi_t, gaps in [(3.0, [1e-4, 0.8e-4, 1.2e-4, 0.9e-4]), (6.0, [1e-4, 0.4e-4, 1e-4]), (2.0, [1e-4, 1.5e-4, 2e-4, 1e-4, 0.5e-4])]:
        m, p = multi_fin(pi_t, gaps, 1.4)
        print(f"    ({pi_t!r}, &{gaps!r}, {m!r}, &{p!r}),")
    for heights, gaps, p0, nd, r in [([5e-3, 4e-3, 6e-3], [1e-4, 0.8e-4, 1.2e-4, 0.9e-4], 3e5, 0, 3.95e-3),
                                     ([5e-3, 4e-3, 6e-3], [1e-4, 0.8e-4, 1.2e-4, 0.9e-4], 3e5, 3, -8e-3),
                                     ([5e-3, 3e-3], [1e-4, 0.4e-4, 1e-4], 6e5, 5, 2e-3)]:
        wpc = n_fin_work(p0, 1e5, 300.0, 1.4, 287.05, 0.12, 7.9e-3, heights, gaps, 2450.0, nd, r, 1e-3)
        print(f"    ({heights!r}, {gaps!r}, {p0!r}, {nd}, {r!r}, {wpc!r}),")
        for t, x in [(True, False), (False, True), (True, True)]:
            wpc = n_fin_work(p0, 1e5, 300.0, 1.4, 287.05, 0.12, 7.9e-3, heights, gaps, 2450.0, nd, r, 1e-3, t, x)
            print(f"        exit temperature {t}, exchange {x}: {wpc!r}")
        for b in ["cv", "isothermal"]:
            wpc = n_fin_work(p0, 1e5, 300.0, 1.4, 287.05, 0.12, 7.9e-3, heights, gaps, 2450.0, nd, r, 1e-3, True, True, b)
            print(f"        {b}, both options: {wpc!r}")
    L = 7.9e-3
    stepped_cases = [
        # land inside, radii falling, a mixed motion, a swirl per cavity
        dict(p0=3e5, radii=[0.126, 0.124, 0.122, 0.120], heights=[5e-3, 4e-3, 6e-3], gaps=[1e-4, 0.8e-4, 1.2e-4, 0.9e-4],
             freq=1800.0, nd=3, motion=(0.5, 0.3, 1.0, L, 0.13), swirl=[20.0, 35.0, 50.0], land_sign=-1, normals=None),
        # a fin facing a riser (n = +e_z), three fins, ND 0 and 5
        dict(p0=4e5, radii=[0.2, 0.21, 0.215], heights=[4e-3, 6e-3], gaps=[1e-4, 1.5e-4, 0.8e-4],
             freq=900.0, nd=0, motion=(0.2, 0.0, 1.0, -L, 0.18), swirl=[0.0, 0.0], land_sign=1, normals=[[0, 1], [1, 0], [0, 1]]),
        dict(p0=4e5, radii=[0.2, 0.21, 0.215], heights=[4e-3, 6e-3], gaps=[1e-4, 1.5e-4, 0.8e-4],
             freq=900.0, nd=5, motion=(0.2, 0.0, 1.0, -L, 0.18), swirl=[0.0, 0.0], land_sign=1, normals=[[0, 1], [1, 0], [0, 1]]),
        # two stepped fins, a rotation
        dict(p0=2e5, radii=[0.15, 0.155], heights=[5e-3], gaps=[1e-4, 1e-4],
             freq=2450.0, nd=2, motion=(0.0, 0.0, 1.0, L / 2, 0.12), swirl=[0.0], land_sign=1, normals=None),
    ]
    for c in stepped_cases:
        wpc = stepped_work(c["p0"], 1e5, 300.0, 1.4, 287.05, c["radii"], L, c["heights"], c["gaps"], c["freq"], c["nd"],
                           c["motion"], c["swirl"], c["land_sign"], c["normals"])
        print(f"    stepped {c['nd']} {c['freq']}: {wpc!r}")
    # The through-flow exchange of a stepped seal: the first case, and the
    # theory manual's stepped reference seal rotating about (-2L, 0.10 m)
    # with a swirl per cavity.
    c = stepped_cases[0]
    for kind in ["angular", "linear"]:
        wpc = stepped_work(c["p0"], 1e5, 300.0, 1.4, 287.05, c["radii"], L, c["heights"], c["gaps"], c["freq"], c["nd"],
                           c["motion"], c["swirl"], c["land_sign"], c["normals"], exchange=kind)
        print(f"    stepped {c['nd']} {c['freq']} with the exchange ({kind}): {wpc!r}")
        for nd in [4, 8]:
            wpc = stepped_work(3e5, 1e5, 300.0, 1.4, 287.05, [0.120, 0.122, 0.124, 0.126], L, [5e-3] * 3, [1e-4] * 4,
                               2450.0, nd, (0.0, 0.0, 1.0, -2 * L, 0.10), [40.0, 60.0, 80.0], 1, None, exchange=kind)
            print(f"    stepped reference ND {nd} with the exchange ({kind}): {wpc!r}")
    # Honeycomb lands (section 15): the first stepped case (land inside, a
    # mixed motion, swirl) with cells of three depths on a moving land,
    # isentropic and isothermal, and the riser case at ND 5.
    for n_poly, label in [(1.4, "isentropic"), (1.0, "isothermal")]:
        c = stepped_cases[0]
        cells = ([2e-3, 0.0, 4.5e-3], 0.85, n_poly, [-90.0, -95.0, -100.0])
        wpc = stepped_work(c["p0"], 1e5, 300.0, 1.4, 287.05, c["radii"], L, c["heights"], c["gaps"], c["freq"], c["nd"],
                           c["motion"], c["swirl"], c["land_sign"], c["normals"], cells=cells)
        print(f"    honeycomb {label}, stepped {c['nd']} {c['freq']}: {wpc!r}")
    c = stepped_cases[2]
    wpc = stepped_work(c["p0"], 1e5, 300.0, 1.4, 287.05, c["radii"], L, c["heights"], c["gaps"], c["freq"], c["nd"],
                       c["motion"], c["swirl"], c["land_sign"], c["normals"], cells=([3e-3, 6e-3], 0.9, 1.4, [0.0, 0.0]))
    print(f"    honeycomb isentropic, riser {c['nd']} {c['freq']}: {wpc!r}")
    # The theory manual's stepped reference with 2.5 mm cells (section 15).
    for nd, want in [(0, 552.933980), (4, 839.791142)]:
        wpc = stepped_work(3e5, 1e5, 300.0, 1.4, 287.05, [0.120, 0.122, 0.124, 0.126], L, [5e-3] * 3, [1e-4] * 4,
                           2450.0, nd, (0.0, 0.0, 1.0, -2 * L, 0.10), [0.0] * 3, cells=([2.5e-3] * 3, 0.9, 1.4, [0.0] * 3))
        print(f"    honeycomb stepped reference ND {nd}: {wpc!r} (theory manual {want})")
    for label, args in [("stator (the theory manual's reference)", ("stator", 0.3)), ("interlocking", ("interlocking", 0.3)), ("stator, inlet_ratio 0.6", ("stator", 0.6)),
                        ("rotor, viscosity 2e-5", ("rotor", 0.3, 2e-5))]:
        print(label, ", ".join(f"{u:.6f}" for u in swirl(*args)))
    for fins_on, ratio, speed in [("rotor", 0.3, 1500.0), ("stator", 0.6, 1500.0), ("interlocking", -0.2, -900.0)]:
        p, m, u = stepped_swirl(fins_on, ratio, speed)
        print(f"stepped {fins_on}, ratio {ratio}, {speed} rad/s: p {', '.join(f'{x:.2f}' for x in p)}; m' {m!r}; U",
              ", ".join(f"{x:.6f}" for x in u))
