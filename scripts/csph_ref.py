#!/usr/bin/python3
"""Reference solutions for csph test cases.

exact_riemann      exact solution of the 1-D Riemann problem for ideal or
                   stiffened gases (Toro, "Riemann Solvers and Numerical
                   Methods for Fluid Dynamics", 3rd ed., ch. 4).
radial_reference   high-resolution 1-D finite-volume solution of a
                   cylindrical / spherical (or planar) explosion problem.
parse_reference    parse the reference string stored in a run's run.json.
reference_profile  evaluate a parsed reference at given positions and time.

Run as a script for a self-check.
"""
import glob
import h5py
import hashlib
import os
import sys
import time

import numpy as np

# ---------------------------------------------------------------------------
# Exact Riemann solver (Toro ch. 4)
#
# Stiffened gas: p = (g-1) rho e - g pinf.  With Pbar = p + pinf the EOS is an
# ideal gas in Pbar (c^2 = g Pbar / rho), and every relation of Toro ch. 4
# holds with p replaced by Pbar on each side (p - pK = Pbar - PbarK), so the
# ideal-gas formulas below are simply written in Pbar.  pinf = 0 is the ideal
# gas.  The velocity/pressure of the star region are common to both sides.
# ---------------------------------------------------------------------------


def _sound(rho, p, g, pinf):
    return np.sqrt(g * (p + pinf) / rho)


def _f_side(p, rho, pk, g, pinf):
    """Pressure function f_K(p) and its derivative (Toro 4.2, 4.3.1)."""
    P, Pk = p + pinf, pk + pinf
    c = np.sqrt(g * Pk / rho)
    if P > Pk:                                   # shock
        A = 2.0 / ((g + 1.0) * rho)
        B = (g - 1.0) / (g + 1.0) * Pk
        q = np.sqrt(A / (P + B))
        return (P - Pk) * q, q * (1.0 - 0.5 * (P - Pk) / (B + P))
    # rarefaction (P -> 0 is the vacuum limit; derivative is infinite there)
    r = P / Pk
    f = 2.0 * c / (g - 1.0) * (r ** ((g - 1.0) / (2.0 * g)) - 1.0)
    df = np.inf if P <= 0 else r ** (-(g + 1.0) / (2.0 * g)) / (rho * c)
    return f, df


def riemann_star(rhoL, uL, pL, rhoR, uR, pR, gamma, pinfL=0.0, pinfR=0.0):
    """Star-region (p*, u*), or None if the data generate a vacuum.

    gamma is a float or a pair (gammaL, gammaR).  Newton iteration on
    f(p) = fL(p) + fR(p) + (uR - uL) = 0 (Toro 4.3), safeguarded by bisection
    because Newton from above the root can jump below the admissible range.
    """
    gL, gR = (gamma, gamma) if np.isscalar(gamma) else gamma
    du = uR - uL

    def f(p):
        fl, dl = _f_side(p, rhoL, pL, gL, pinfL)
        fr, dr = _f_side(p, rhoR, pR, gR, pinfR)
        return fl + fr + du, dl + dr, fl, fr

    # Smallest admissible pressure: Pbar >= 0 on both sides (p >= 0 ideal).
    pmin = max(-pinfL, -pinfR)
    if f(pmin)[0] >= 0.0:        # pressure positivity condition (Toro 4.6.3)
        return None
    cL, cR = _sound(rhoL, pL, gL, pinfL), _sound(rhoR, pR, gR, pinfR)
    # PVRS guess (Toro 4.3.2), kept strictly inside the admissible range
    p = 0.5 * (pL + pR) - 0.125 * du * (rhoL + rhoR) * (cL + cR)
    scale = abs(pL) + abs(pR) + pinfL + pinfR
    p = max(p, pmin + 1e-6 * scale)
    lo, hi = pmin, None          # bracket: f(lo) < 0 < f(hi)
    for _ in range(200):
        fp, dfp, _, _ = f(p)
        if fp < 0:
            lo = p
        else:
            hi = p
        pn = p - fp / dfp
        if not (pn > lo and (hi is None or pn < hi)):   # left the bracket
            pn = 0.5 * (lo + hi) if hi is not None else 2.0 * p - pmin
        if abs(pn - p) <= 1e-14 * (abs(pn) + pinfL + pinfR + 1e-300):
            p = pn
            break
        p = pn
    _, _, fl, fr = f(p)
    return p, 0.5 * (uL + uR) + 0.5 * (fr - fl)       # u* (Toro 4.2)


def _sample_left(S, rho, u, p, g, pinf, pstar, ustar):
    """Solution left of the contact at similarity coordinates S = (x-x0)/t
    (Toro 4.4-4.5).  pstar None: the left wave is a rarefaction into
    vacuum (Toro 4.6); for S beyond its tail the state is vacuum, where
    we return rho = p = 0 and u = S (continuous with the fan tail)."""
    P = p + pinf
    c = np.sqrt(g * P / rho)
    gm = (g - 1.0) / (g + 1.0)
    R, U, Pb = (np.full_like(S, v) for v in (rho, u, P))
    vac = np.zeros(S.shape, bool)
    # rarefaction-fan state (Toro 4.4), evaluated everywhere, used only inside the fan
    with np.errstate(all="ignore"):
        base = 2.0 / (g + 1.0) + gm / c * (u - S)
        Rf = rho * base ** (2.0 / (g - 1.0))
        Uf = 2.0 / (g + 1.0) * (c + 0.5 * (g - 1.0) * u + S)
        Pf = P * base ** (2.0 * g / (g - 1.0))
    if pstar is None:                                  # rarefaction to vacuum
        head, tail = u - c, u + 2.0 * c / (g - 1.0)
        fan = (S > head) & (S < tail)
        vac = S >= tail
    else:
        Ps = pstar + pinf
        if Ps > P:                                     # left shock
            SL = u - c * np.sqrt((g + 1.0) / (2 * g) * Ps / P + (g - 1.0) / (2 * g))
            star = S > SL
            fan = np.zeros(S.shape, bool)
            rs = rho * (Ps / P + gm) / (gm * Ps / P + 1.0)   # shock Hugoniot
        else:                                          # left rarefaction
            head = u - c
            tail = ustar - c * (Ps / P) ** ((g - 1.0) / (2 * g))
            fan = (S > head) & (S < tail)
            star = S >= tail
            rs = rho * (Ps / P) ** (1.0 / g)                  # isentrope
        R[star], U[star], Pb[star] = rs, ustar, Ps
    R[fan], U[fan], Pb[fan] = Rf[fan], Uf[fan], Pf[fan]
    p_out = Pb - pinf
    with np.errstate(all="ignore"):
        e = (p_out + g * pinf) / ((g - 1.0) * R)
    R[vac], U[vac], p_out[vac], e[vac] = 0.0, S[vac], 0.0, 0.0
    return R, U, p_out, e


def exact_riemann(rhoL, uL, pL, rhoR, uR, pR, gamma, x, t, x0,
                  pinfL=0.0, pinfR=0.0):
    """Exact Riemann solution sampled at positions x at time t, diaphragm at x0.

    gamma: float, or (gammaL, gammaR).  pinfL/pinfR: stiffened-gas constants
    (0 = ideal gas).  Returns arrays (rho, u, p, e).  Handles shocks,
    rarefactions, vacuum generation and vacuum initial states (rho = 0).
    """
    gL, gR = (float(gamma),) * 2 if np.isscalar(gamma) else map(float, gamma)
    x = np.atleast_1d(np.asarray(x, float))
    if t > 0:
        S = (x - x0) / t
    else:                         # t = 0: the initial data
        S = np.where(x <= x0, -1e300, 1e300)
    left_vac, right_vac = rhoL <= 0.0, rhoR <= 0.0
    if left_vac and right_vac:
        z = np.zeros_like(S)
        return z, z.copy(), z.copy(), z.copy()
    if right_vac:                 # left state expands into vacuum (Toro 4.6.1)
        return _sample_left(S, rhoL, uL, pL, gL, pinfL, None, None)
    if left_vac:                  # mirror image of the above
        r, u, p, e = _sample_left(-S, rhoR, -uR, pR, gR, pinfR, None, None)
        return r, -u, p, e
    star = riemann_star(rhoL, uL, pL, rhoR, uR, pR, (gL, gR), pinfL, pinfR)
    if star is None:              # vacuum generated in the middle (Toro 4.6.3)
        pstar = ustar = None
        cL, cR = _sound(rhoL, pL, gL, pinfL), _sound(rhoR, pR, gR, pinfR)
        split = 0.5 * (uL + 2 * cL / (gL - 1) + uR - 2 * cR / (gR - 1))
    else:
        pstar, ustar = star
        split = ustar             # the contact
    left = S <= split
    out = [np.empty_like(S) for _ in range(4)]
    a = _sample_left(S[left], rhoL, uL, pL, gL, pinfL, pstar, ustar)
    # right side = left solver applied to the mirrored problem (x -> -x, u -> -u)
    b = _sample_left(-S[~left], rhoR, -uR, pR, gR, pinfR, pstar,
                     None if ustar is None else -ustar)
    b = (b[0], -b[1], b[2], b[3])
    for q, qa, qb in zip(out, a, b):
        q[left], q[~left] = qa, qb
    return tuple(out)


# ---------------------------------------------------------------------------
# Radial (cylindrical/spherical) finite-volume reference
#
# d(r^a U)/dt + d(r^a F)/dr = (0, a r^(a-1) p, 0),  a = alpha (0, 1, 2).
# Cell volumes V_i = [r^(a+1)]/(a+1) and face areas A = r^a; the pressure
# source integrated over a cell is p_i (A_{i+1/2} - A_{i-1/2}), so a fluid at
# rest with uniform pressure stays exactly at rest.  MUSCL reconstruction of
# primitive variables with the van Leer limiter, HLLC flux (Toro ch. 10), SSP
# RK2 (Heun) in time, reflecting walls at r = 0 and r = rmax.
# ---------------------------------------------------------------------------


def _hllc(WL, WR, g):
    """HLLC flux (Toro 10.4) with Davis wave-speed estimates (Toro 10.5.1)."""
    rl, ul, pl = WL
    rr, ur, pr = WR
    cl, cr = np.sqrt(g * pl / rl), np.sqrt(g * pr / rr)
    El = pl / (g - 1) + 0.5 * rl * ul * ul
    Er = pr / (g - 1) + 0.5 * rr * ur * ur
    SL = np.minimum(ul - cl, ur - cr)
    SR = np.maximum(ul + cl, ur + cr)
    Ss = (pr - pl + rl * ul * (SL - ul) - rr * ur * (SR - ur)) / \
         (rl * (SL - ul) - rr * (SR - ur))
    FL = np.array([rl * ul, rl * ul * ul + pl, ul * (El + pl)])
    FR = np.array([rr * ur, rr * ur * ur + pr, ur * (Er + pr)])
    UL = np.array([rl, rl * ul, El])
    UR = np.array([rr, rr * ur, Er])

    def ustar(r, u, p, E, S):     # HLLC star state (Toro 10.4)
        k = r * (S - u) / (S - Ss)
        return np.array([k, k * Ss, k * (E / r + (Ss - u) * (Ss + p / (r * (S - u))))])

    FsL = FL + SL * (ustar(rl, ul, pl, El, SL) - UL)
    FsR = FR + SR * (ustar(rr, ur, pr, Er, SR) - UR)
    return np.where(SL >= 0, FL, np.where(Ss >= 0, FsL, np.where(SR > 0, FsR, FR)))


def _vanleer(a, b):
    with np.errstate(all="ignore"):
        return np.where(a * b > 0, 2 * a * b / (a + b), 0.0)


def _radial_solve(rho_in, p_in, rho_out, p_out, g, r0, t, rmax, n, alpha, cfl):
    edges = np.linspace(0.0, rmax, n + 1)
    rc = 0.5 * (edges[1:] + edges[:-1])
    A = edges ** alpha                                   # face areas (0**0 = 1)
    V = np.diff(edges ** (alpha + 1)) / (alpha + 1)      # cell volumes
    dA = np.diff(A)                                      # pressure source
    dr = rmax / n
    rho = np.where(rc < r0, rho_in, rho_out)
    p = np.where(rc < r0, p_in, p_out)
    U = np.array([rho, 0 * rho, p / (g - 1)])

    def prim(U):
        r = U[0]
        u = U[1] / r
        return np.array([r, u, (g - 1) * (U[2] - 0.5 * r * u * u)])

    def rhs(U):
        W = prim(U)
        # two reflecting ghost cells each side: mirror rho, p; negate u
        sgn = np.array([[1.0], [-1.0], [1.0]])
        Wg = np.concatenate([W[:, 1::-1] * sgn, W, W[:, :-3:-1] * sgn], axis=1)
        s = _vanleer(Wg[:, 1:-1] - Wg[:, :-2], Wg[:, 2:] - Wg[:, 1:-1])
        WL = Wg[:, 1:-2] + 0.5 * s[:, :-1]               # left state at faces
        WR = Wg[:, 2:-1] - 0.5 * s[:, 1:]                # right state at faces
        with np.errstate(divide="ignore", invalid="ignore"):  # masked np.where branches
            F = _hllc(WL, WR, g) * A                     # area-weighted fluxes
        L = -(F[:, 1:] - F[:, :-1]) / V
        L[1] += W[2] * dA / V
        return L, W

    tnow, steps = 0.0, 0
    while tnow < t:
        L1, W = rhs(U)
        dt = cfl * dr / np.max(np.abs(W[1]) + np.sqrt(g * W[2] / W[0]))
        dt = min(dt, t - tnow)
        U1 = U + dt * L1
        U = 0.5 * (U + U1 + dt * rhs(U1)[0])
        tnow += dt
        steps += 1
    W = prim(U)
    if not (np.all(W[0] > 0) and np.all(W[2] > 0)):
        raise RuntimeError("radial_reference: lost positivity")
    return rc, W[0], W[1], W[2]


def radial_reference(rho_in, p_in, rho_out, p_out, gamma, r0, t, rmax=1.0,
                     ncell=4000, alpha=1, cache=None, cfl=0.4):
    """Radial explosion/implosion (fluid at rest, state 'in' for r < r0).

    alpha = 1 cylindrical, 2 spherical (0 planar, for testing).  Returns
    (r_centres, rho, u, p).  cache: a directory; results are stored there in
    an .npz named by a hash of all parameters, so repeated calls are free.
    """
    args = (rho_in, p_in, rho_out, p_out, gamma, r0, t, rmax)
    key = ",".join(repr(float(v)) for v in args) + f",{int(ncell)},{int(alpha)},{float(cfl)!r}"
    path = None
    if cache:
        os.makedirs(cache, exist_ok=True)
        path = os.path.join(cache, "radial_%s.npz" % hashlib.sha1(key.encode()).hexdigest()[:16])
        if os.path.exists(path):
            with np.load(path) as d:
                if str(d["key"]) == key:
                    return d["r"], d["rho"], d["u"], d["p"]
    r, rho, u, p = _radial_solve(*map(float, args), int(ncell), int(alpha), float(cfl))
    if path:
        tmp = path + ".tmp%d" % os.getpid()
        with open(tmp, "wb") as fh:                      # atomic: no torn cache
            np.savez(fh, key=key, r=r, rho=rho, u=u, p=p)
        os.replace(tmp, path)
    return r, rho, u, p


# ---------------------------------------------------------------------------
# Reference strings (run.json "reference")
# ---------------------------------------------------------------------------


# Kingery-Bulmash peak incident overpressure of a free-air TNT burst (docs/materials.md: Kingery &
# Bulmash, ARBRL-TR-02555, 1984; the polynomial of Swisdak, DTIC ADA526744, 1994; 0.0531 <= Z <= 40)
_KB_K = (-0.214362789151, 1.35034249993)
_KB_C = (2.611368669, -1.69012801396, 0.00804973591951, 0.336743114941, -0.00516226351334, -0.0809228619888,
         -0.00478507266747, 0.00793030472242, 0.0007684469735)


def kingery_bulmash(Z):
    """peak incident overpressure (Pa) at scaled distance Z = R / W^(1/3) (m/kg^(1/3)); 935 kPa at Z = 1"""
    U = _KB_K[0] + _KB_K[1] * np.log10(Z)
    return 1e3 * 10 ** sum(c * U**i for i, c in enumerate(_KB_C))


def parse_reference(s):
    """'kind:k1=v1,k2=v2,...' -> (kind, {k: float}).  ValueError if malformed."""
    if not s or ":" not in s:
        raise ValueError("reference string %r is empty or has no 'kind:'" % s)
    kind, _, rest = s.partition(":")
    prm = {}
    for item in filter(None, (i.strip() for i in rest.split(","))):
        k, eq, v = item.partition("=")
        if not eq:
            raise ValueError("reference item %r is not key=value" % item)
        prm[k.strip()] = float(v)
    return kind.strip(), prm


def reference_profile(kind, prm, x, t, cache=None):
    """(rho, u, p) of a parsed reference at coordinates x (x or r), time t."""
    g = prm.get("gamma", 1.4)
    if kind == "riemann":
        gam = (prm.get("gammaL", g), prm.get("gammaR", g))
        rho, u, p, _ = exact_riemann(prm["rhoL"], prm.get("uL", 0.0), prm["pL"],
                                     prm["rhoR"], prm.get("uR", 0.0), prm["pR"],
                                     gam, x, t, prm["x0"],
                                     prm.get("pinfL", 0.0), prm.get("pinfR", 0.0))
        return rho, u, p
    if kind == "radial":
        r, rho, u, p = radial_reference(prm["rhoL"], prm["pL"], prm["rhoR"], prm["pR"],
                                        g, prm["r0"], t, prm.get("rmax", 1.0),
                                        int(prm.get("ncell", 4000)),
                                        int(prm.get("alpha", 1)), cache)
        return tuple(np.interp(x, r, q) for q in (rho, u, p))
    if kind == "wave":
        # right-going linear acoustic wave (cases/acoustic_wave.opts): exact solution of the
        # linearised Euler equations, drho = A rho0 sin(2 pi (x - c t)/lambda)
        rho0, p0, A, lam = prm["rho0"], prm["p0"], prm["amp"], prm["lambda"]
        c = np.sqrt(g * p0 / rho0)
        s = A * np.sin(2 * np.pi * (np.asarray(x) - c * t) / lam)
        return rho0 * (1 + s), c * s, p0 + c * c * rho0 * s
    if kind == "noh":
        # Noh (1987): cold gas at u0 onto the centre; shock speed D = (gamma - 1) u0 / 2,
        # rho2 = rho0 ((gamma+1)/(gamma-1))^j, p2 = rho2 (gamma - 1) u0^2 / 2 ... with j = 1, 2, 3
        j, u0, rho0 = int(prm.get("j", 2)), prm.get("u0", 1.0), prm.get("rho0", 1.0)
        r = np.abs(np.asarray(x, dtype=float))
        D = 0.5 * (g - 1) * u0
        rho2 = rho0 * ((g + 1) / (g - 1)) ** j
        inside = r < D * t
        rho = np.where(inside, rho2, rho0 * (1 + u0 * t / np.maximum(r, 1e-300)) ** (j - 1))
        u = np.where(inside, 0.0, -u0)
        p = np.where(inside, 0.5 * (g - 1) * rho2 * u0 ** 2, 0.0)
        return rho, u, p
    if kind == "sedov":
        import sedov
        return sedov.sedov_profile(prm["E"], prm.get("rho0", 1.0), g, int(prm.get("j", 2)), t, np.abs(np.asarray(x, dtype=float)))
    raise ValueError("unknown reference kind %r" % kind)


# ---------------------------------------------------------------------------
# Self-check
# ---------------------------------------------------------------------------


def _selfcheck():
    # Toro Tables 4.1/4.2: tests 1-5, exact star pressure and velocity
    tests = [((1.0, 0.0, 1.0, 0.125, 0.0, 0.1), 0.30313, 0.92745),
             ((1.0, -2.0, 0.4, 1.0, 2.0, 0.4), 0.00189, 0.0),
             ((1.0, 0.0, 1000.0, 1.0, 0.0, 0.01), 460.894, 19.5975),
             ((1.0, 0.0, 0.01, 1.0, 0.0, 100.0), 46.0950, -6.19633),
             ((5.99924, 19.5975, 460.894, 5.99242, -6.19633, 46.0950), 1691.64, 8.68975)]
    for i, (w, ps, us) in enumerate(tests, 1):
        p, u = riemann_star(*w, 1.4)
        print("Toro test %d: p* = %.6g  u* = %.6g  (table: %g, %g)" % (i, p, u, ps, us))
        # tables give 5-6 significant figures: 1e-4 absolute, relative if large
        assert abs(p - ps) <= 1e-4 * max(1, ps) and abs(u - us) <= 1e-4 * max(1, abs(us)), i
    # Sampled Sod solution: star densities (Toro ch. 4 test 1: 0.42632, 0.26557)
    xc = 0.5 + 0.92745 * 0.25                     # contact position at t = 0.25
    x = np.array([xc - 1e-3, xc + 1e-3])
    rho, u, p, e = exact_riemann(1, 0, 1, 0.125, 0, 0.1, 1.4, x, 0.25, 0.5)
    print("Sod rho*L = %.5f rho*R = %.5f" % tuple(rho))
    assert abs(rho[0] - 0.42632) < 1e-4 and abs(rho[1] - 0.26557) < 1e-4
    # Vacuum generation (Toro 4.6.3): middle state must be vacuum
    rho, u, p, e = exact_riemann(1, -5, 0.4, 1, 5, 0.4, 1.4, np.array([0.5]), 0.1, 0.5)
    assert rho[0] == 0 and p[0] == 0
    # Conservation of the sampled solution for a stiffened-gas | ideal-gas
    # interface (different gammas): over [-1, 1], before the waves leave,
    # int U(x, t) dx = int U(x, 0) dx + t (F(U_L) - F(U_R)).
    gL, gR, piL, t = 4.4, 1.4, 600.0, 1e-2
    (rL, pL), (rR, pR) = (1.0, 1e3), (0.01, 1.0)          # both at rest
    xs = np.linspace(-1, 1, 400001)
    rho, u, p, e = exact_riemann(rL, 0, pL, rR, 0, pR, (gL, gR), xs, t, 0.0, piL, 0.0)
    lhs = np.trapz([rho, rho * u, rho * (e + 0.5 * u * u)], xs)
    EL, ER = (pL + gL * piL) / (gL - 1), pR / (gR - 1)     # rho e at rest
    rhs = np.array([rL + rR, t * (pL - pR), EL + ER])
    defect = np.abs(lhs - rhs) / np.array([rL, t * pL, EL])
    print("stiffened-gas Riemann conservation defect (mass, mom, energy): %.1e %.1e %.1e"
          % tuple(defect))
    assert np.all(defect < 1e-3)

    # Radial solver.  Planar (alpha=0) Sod against the exact solution first.
    t0 = time.time()
    r, rho, u, p = radial_reference(1, 1, 0.125, 0.1, 1.4, 0.5, 0.2, ncell=2000, alpha=0)
    er = exact_riemann(1, 0, 1, 0.125, 0, 0.1, 1.4, r, 0.2, 0.5)
    l1 = [np.mean(np.abs(a - b)) for a, b in zip((rho, u, p), er)]
    print("radial solver alpha=0, 2000 cells vs exact Sod: L1 rho %.2e u %.2e p %.2e (%.1f s)"
          % (*l1, time.time() - t0))
    assert max(l1) < 5e-3
    # Cylindrical Sod: 1000 vs 2000 cells (fine pairs averaged by volume)
    res = {}
    for n in (1000, 2000, 4000):
        t0 = time.time()
        res[n] = radial_reference(1, 1, 0.125, 0.1, 1.4, 0.5, 0.2, ncell=n, alpha=1)
        print("cylindrical Sod, %d cells: %.1f s" % (n, time.time() - t0))

    def coarsen(sol):
        r = sol[0]
        w = r.reshape(-1, 2)                           # volume ~ r dr (cylindrical)
        return [(q.reshape(-1, 2) * w).sum(1) / w.sum(1) for q in sol[1:]]
    for a, b in ((1000, 2000), (2000, 4000)):
        d = [np.mean(np.abs(x - y)) for x, y in zip(res[a][1:], coarsen(res[b]))]
        print("cylindrical Sod L1 difference %d vs %d cells: rho %.2e  u %.2e  p %.2e"
              % (a, b, *d))
        assert max(d) < 1e-2
    print("csph_ref self-check: OK")


if __name__ == "__main__":
    _selfcheck()
    sys.exit(0)


def transverse_noise(outdir, margin=0.01):
    """Snapshots of a planar Riemann problem (a 'riemann' reference, right-going shock into gas at
    rest): [(t, std of the transverse velocity u_y, particle count)] over the shocked gas between the
    contact + margin and the shock - margin, for every snapshot after t = 0. u_y is zero by symmetry:
    what it holds is the lattice's own noise (docs/method-notes.md 7d)."""
    import json
    kind, prm = parse_reference(json.load(open(os.path.join(outdir, "run.json")))["reference"])
    if kind != "riemann":
        raise ValueError("transverse_noise needs a planar Riemann reference, not %r" % kind)
    g, rhoR, pR, uR = prm.get("gamma", 1.4), prm["rhoR"], prm["pR"], prm.get("uR", 0.0)
    pstar, ustar = riemann_star(prm["rhoL"], prm.get("uL", 0.0), prm["pL"], rhoR, uR, pR, g)
    shock = uR + _sound(rhoR, pR, g, 0.0) * np.sqrt((g + 1) / (2 * g) * pstar / pR + (g - 1) / (2 * g))  # Toro 4.59
    out = []
    for fn in sorted(glob.glob(os.path.join(outdir, "snap_*.h5")))[1:]:
        with h5py.File(fn) as f:
            t, x, uy = float(f.attrs["time"]), f["position"][:, 0], f["velocity"][:, 1]
        sel = (x > prm["x0"] + ustar * t + margin) & (x < prm["x0"] + shock * t - margin)
        out.append((t, float(uy[sel].std()) if sel.sum() > 2 else 0.0, int(sel.sum())))
    return out


def shock_position_error(outdir, run, cache):
    """|x_shock(run) - x_shock(exact)|: the exact shock is the largest pressure jump of the
    reference profile (contacts carry none); the run's is where its pressure crosses the mid
    value of that jump, nearest to the exact position."""
    ref = run.get("reference", "")
    if not ref:
        return float("nan")
    kind, prm = parse_reference(ref)
    snap = sorted(glob.glob(os.path.join(outdir, "snap_*.h5")))[-1]
    with h5py.File(snap) as f:
        t, x, p = float(f.attrs["time"]), f["position"][:, 0], f["pressure"][()]
    lo, hi = prm.get("xmin", x.min()), prm.get("xmax", x.max())
    xs = np.linspace(max(lo, 0 if kind in ("noh", "sedov", "radial") else lo), hi, 20001)
    _, _, pr = reference_profile(kind, prm, xs, t, cache)
    jump = np.abs(np.diff(pr))
    k = int(np.argmax(jump))
    if jump[k] < 1e-3 * max(np.max(np.abs(pr)), 1e-300):
        return float("nan")  # no shock (e.g. the 123 problem)
    xs_exact, pmid = 0.5 * (xs[k] + xs[k + 1]), 0.5 * (pr[k] + pr[k + 1])
    o = np.argsort(x)
    xo, po = x[o], p[o]
    cross = np.where(np.diff(np.sign(po - pmid)) != 0)[0]
    if len(cross) == 0:
        return float("inf")
    xc = 0.5 * (xo[cross] + xo[cross + 1])
    return float(np.min(np.abs(xc - xs_exact)))
