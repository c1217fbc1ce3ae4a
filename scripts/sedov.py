#!/usr/bin/python3
"""Self-similar Sedov-Taylor blast wave (planar / line / point explosion).

References: L. I. Sedov, "Similarity and Dimensional Methods in Mechanics"
(1959), ch. IV; Landau & Lifshitz, Fluid Mechanics, section 106; J. R. Kamm &
F. X. Timmes, LA-UR-07-2849 (2007), which tabulates alpha = xi0^-(j+2).

Problem: ideal gas (gamma), uniform ambient density rho0, at rest, zero
pressure; energy E released at t = 0 at a point (j = 3), on a line (j = 2,
E per unit length) or on a plane (j = 1, E per unit area, shared by both
half-spaces x < 0 and x > 0).  The shock radius is

    R(t) = xi0 (E t^2 / rho0)^(1/(j+2)),   D = dR/dt = delta R / t,
    delta = 2/(j+2).

Similarity variables (xi = r/R, lambda = ln xi), Landau-Lifshitz form:

    u = delta (r/t) V(xi),  rho = rho0 G(xi),  c^2 = gamma p/rho
                                                = delta^2 (r/t)^2 Z(xi).

Substituting into the Euler equations (continuity with the (j-1) u/r term,
momentum, entropy conservation D/Dt ln(p/rho^gamma) = 0) gives, with
' = d/d lambda:

    (V-1) (ln G)' + V' + j V = 0
    (V-1) V' + V^2 - V/delta + (Z/gamma) (2 + (ln G)' + (ln Z)') = 0
    (V-1) [(1-gamma) (ln G)' + (ln Z)'] + 2 V - 2/delta = 0

so that  V' = [j Z (V - 1/gamma) - V (V-1) (V - 1/delta)] / [(V-1)^2 - Z].
Strong-shock (Rankine-Hugoniot) values at xi = 1:

    V = 2/(gamma+1),  G = (gamma+1)/(gamma-1),  Z = 2 gamma (gamma-1)/(gamma+1)^2.

Integrating (V, G, Z) inward is unstable: the solution has to run into the
singular point V -> 1/gamma, Z -> infinity at xi -> 0, and perturbations
grow like xi^-j.  We therefore use the first integral of the system
(Sedov's energy integral): the energy inside any surface xi = const is
constant in time, so the energy flux through it vanishes,
u (rho u^2/2 + gamma p/(gamma-1)) = (xi D) (rho u^2/2 + p/(gamma-1)), i.e.

    Z = gamma (gamma-1) V^2 (1-V) / (2 (gamma V - 1))        (any j),

which is satisfied by the shock values.  With w = gamma V - 1 and
y = ln w the reduced system is regular all the way to xi = 0:

    y'      = gamma V [A V - (j+2)/2] / [w (1-V) - gamma (gamma-1) V^2/2],
              A = (j (gamma-1) + 2)/2,
    (ln G)' = (w y'/gamma + j V) / (1 - V),

and y' -> 2 + j/(gamma-1) as xi -> 0 (so V - 1/gamma ~ xi^(2+j/(gamma-1)),
rho ~ xi^(j/(gamma-1)), p -> const, T -> infinity).  The script checks the
reduced system against the unreduced 3-variable one near the shock.

Output profile: rho = rho0 G, u = D xi V, p = rho0 D^2 P with
P = xi^2 G Z / gamma (P = 2/(gamma+1) at the shock, finite at the centre).

Energy integral (A_j = 2, 2 pi, 4 pi for j = 1, 2, 3):

    E = int_0^R (rho u^2/2 + p/(gamma-1)) A_j r^(j-1) dr
      = A_j rho0 D^2 R^j int_0^1 (G xi^2 V^2/2 + P/(gamma-1)) xi^(j-1) dxi
      = A_j delta^2 xi0^(j+2) E I,
    I = int_0^1 (G V^2/2 + G Z/(gamma (gamma-1))) xi^(j+1) dxi,

hence alpha = A_j delta^2 I and xi0 = alpha^(-1/(j+2)).  I is integrated
with the ODEs down to xi_min = 1e-6; the analytic tail below xi_min
(P = P_c constant, kinetic part negligible) adds P_c xi_min^j/(j (gamma-1)).

Planar convention: A_1 = 2, i.e. E is the total energy per unit area of the
slab -|x| < R (both shocks).  Kamm & Timmes / ExactPack use dV = dr (one
half-space), so their E corresponds to E/2 here (pass 2 E_KT).  Supported:
gamma > 1 (j = 1, 2), 1 < gamma <= 7 (j = 3).

For r < xi_min R the innermost values are extended with the asymptotic
scalings u ~ r, p = const, rho ~ r^(j/(gamma-1)).

API
    sedov_xi0(gamma, j)                      -> xi0
    sedov_alpha(gamma, j)                    -> alpha = xi0^-(j+2)
    sedov_shock(E, rho0, gamma, j, t)        -> (R, dR/dt)
    sedov_profile(E, rho0, gamma, j, t, r)   -> (rho, u, p) arrays

Run as a script for a self-check.
"""
import functools
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

XI_MIN = 1e-6
_RTOL = 1e-12
_ATOL = 1e-14


def _check_args(gamma, j):
    j = int(j)
    if j not in (1, 2, 3):
        raise ValueError("j must be 1 (planar), 2 (cylindrical) or 3 (spherical)")
    gamma = float(gamma)
    if not gamma > 1.0:
        raise ValueError("gamma must be > 1")
    if j == 3 and gamma > 7.0:
        # (j+2)/(j(gamma-1)+2) < 2/(gamma+1): the numerator of y' changes sign
        # behind the shock (the "vacuum" regime of Kamm & Timmes), not handled
        raise ValueError("spherical case supported for gamma <= 7 only")
    return gamma, j


def _area_factor(j):
    return {1: 2.0, 2: 2.0 * math.pi, 3: 4.0 * math.pi}[j]


def _reduced_rhs(gamma, j):
    """RHS in lambda = ln xi of (y = ln(gamma V - 1), ln G, I)."""
    A = 0.5 * (j * (gamma - 1.0) + 2.0)
    B = 0.5 * (j + 2.0)
    c1 = 0.5 * gamma * (gamma - 1.0)
    gm1g = gamma * (gamma - 1.0)

    def rhs(lam, s):
        y, lnG = s[0], s[1]
        w = math.exp(y)
        V = (1.0 + w) / gamma
        omv = 1.0 - V
        dy = gamma * V * (A * V - B) / (w * omv - c1 * V * V)
        dlnG = (w * dy / gamma + j * V) / omv
        # energy integrand times dxi/dlambda = xi:
        # (G V^2/2 + G Z/(gamma(gamma-1))) xi^(j+2), Z from the energy integral
        G = math.exp(lnG)
        lnZ = math.log(c1 * V * V * omv) - y
        xi_pow = math.exp((j + 2) * lam)
        dI = (0.5 * G * V * V + math.exp(lnG + lnZ) / gm1g) * xi_pow
        return [dy, dlnG, dI]

    return rhs


def _grid():
    """Fine xi grid in (XI_MIN, 1], dense near the shock."""
    parts = [np.geomspace(XI_MIN, 1.0, 3001),
             np.linspace(0.0, 1.0, 20001)[1:],
             1.0 - np.geomspace(1e-9, 2e-2, 800)]
    xi = np.unique(np.concatenate(parts))
    xi = xi[(xi >= XI_MIN) & (xi <= 1.0)]
    return xi


@functools.lru_cache(maxsize=64)
def _table(gamma, j):
    """Dimensionless profile for (gamma, j).

    Returns dict with xi grid (ascending), G, U = xi V, P = xi^2 G Z/gamma,
    alpha, xi0 and the innermost values for the centre extension.
    """
    gamma, j = _check_args(gamma, j)
    Vs = 2.0 / (gamma + 1.0)
    Gs = (gamma + 1.0) / (gamma - 1.0)
    ws = gamma * Vs - 1.0          # = (gamma-1)/(gamma+1)
    lam_min = math.log(XI_MIN)
    sol = solve_ivp(_reduced_rhs(gamma, j), (0.0, lam_min),
                    [math.log(ws), math.log(Gs), 0.0],
                    method="DOP853", rtol=_RTOL, atol=_ATOL, dense_output=True)
    if not sol.success:
        raise RuntimeError("Sedov ODE integration failed: " + sol.message)
    xi = _grid()
    lam = np.log(xi)
    y, lnG, _ = sol.sol(lam)
    y[-1], lnG[-1] = math.log(ws), math.log(Gs)   # exact shock values
    w = np.exp(y)
    V = (1.0 + w) / gamma
    lnZ = np.log(0.5 * gamma * (gamma - 1.0) * V * V * (1.0 - V)) - y
    G = np.exp(lnG)
    P = np.exp(2.0 * lam + lnG + lnZ) / gamma
    P[-1] = 2.0 / (gamma + 1.0)
    # energy integral: ODE part from xi_min to 1 (integrated from 1 downward,
    # so the accumulated value is -I) plus the analytic centre tail
    I = -sol.y[2, -1] + P[0] * XI_MIN ** j / (j * (gamma - 1.0))
    delta = 2.0 / (j + 2.0)
    alpha = _area_factor(j) * delta * delta * I
    xi0 = alpha ** (-1.0 / (j + 2.0))
    return dict(gamma=gamma, j=j, xi=xi, G=G, U=xi * V, V=V, P=P, Z=np.exp(lnZ),
                alpha=alpha, xi0=xi0, rho_exp=j / (gamma - 1.0))


def sedov_alpha(gamma, j):
    """alpha = E / (rho0 R^(j+2) / t^2) = xi0^-(j+2) (Kamm & Timmes 2007)."""
    return _table(float(gamma), int(j))["alpha"]


def sedov_xi0(gamma, j):
    """Dimensionless shock-radius constant: R = xi0 (E t^2/rho0)^(1/(j+2))."""
    return _table(float(gamma), int(j))["xi0"]


def sedov_shock(E, rho0, gamma, j, t):
    """Shock radius R(t) and speed dR/dt."""
    j = int(j)
    if not t > 0:
        raise ValueError("t must be > 0")
    R = sedov_xi0(gamma, j) * (E * t * t / rho0) ** (1.0 / (j + 2.0))
    return R, 2.0 / (j + 2.0) * R / t


def sedov_profile(E, rho0, gamma, j, t, r):
    """Density, velocity, pressure of the Sedov-Taylor solution at radii r, time t.

    r is the distance from the centre (point/line) or, for j = 1, the signed
    coordinate normal to the plane (u then has the sign of x).  Points with
    |r| <= R are inside the blast (|r| = R gives the post-shock state); outside
    is the ambient gas (rho0, 0, 0).
    """
    tab = _table(float(gamma), int(j))
    j = tab["j"]
    r = np.asarray(r, dtype=float)
    if j > 1 and np.any(r < 0):
        raise ValueError("radii must be >= 0 for j = 2, 3")
    R, D = sedov_shock(E, rho0, gamma, j, t)
    xi = np.abs(r) / R
    xg = tab["xi"]
    rho = rho0 * np.interp(xi, xg, tab["G"])
    u = D * np.interp(xi, xg, tab["U"])
    p = rho0 * D * D * np.interp(xi, xg, tab["P"])
    core = xi < xg[0]
    if np.any(core):
        s = xi[core] / xg[0]
        rho[core] = rho0 * tab["G"][0] * s ** tab["rho_exp"]
        u[core] = D * tab["V"][0] * xi[core]
        p[core] = rho0 * D * D * tab["P"][0]
    out = xi > 1.0
    rho[out], u[out], p[out] = rho0, 0.0, 0.0
    if j == 1:
        u = u * np.where(r < 0, -1.0, 1.0)
    return rho, u, p


# ---------------------------------------------------------------------------
# self-check
# ---------------------------------------------------------------------------

def _full_system_check(gamma, j, xi_end=0.3):
    """Integrate the unreduced (V, ln G, ln Z) system from the shock to xi_end
    and return the max relative deviation from the reduced solution."""
    d = 2.0 / (j + 2.0)

    def rhs(lam, s):
        V, lnG, lnZ = s
        Z = math.exp(lnZ)
        dV = (j * Z * (V - 1.0 / gamma) - V * (V - 1.0) * (V - 1.0 / d)) / \
             ((V - 1.0) ** 2 - Z)
        dlnG = -(dV + j * V) / (V - 1.0)
        dlnZ = (2.0 / d - 2.0 * V) / (V - 1.0) + (gamma - 1.0) * dlnG
        return [dV, dlnG, dlnZ]

    s0 = [2.0 / (gamma + 1.0), math.log((gamma + 1.0) / (gamma - 1.0)),
          math.log(2.0 * gamma * (gamma - 1.0) / (gamma + 1.0) ** 2)]
    tab = _table(gamma, j)
    xg = tab["xi"][tab["xi"] >= xi_end]
    sol = solve_ivp(rhs, (0.0, math.log(xi_end)), s0, method="DOP853",
                    rtol=1e-12, atol=1e-14, dense_output=True)
    V, lnG, lnZ = sol.sol(np.log(xg))
    err = max(np.max(np.abs(V / tab["V"][-len(xg):] - 1)),
              np.max(np.abs(np.exp(lnG) / tab["G"][-len(xg):] - 1)),
              np.max(np.abs(np.exp(lnZ) / tab["Z"][-len(xg):] - 1)))
    return err


def _energy_of_profile(E, rho0, gamma, j, t):
    """Total energy of the sampled profile on an independent r grid."""
    R, _ = sedov_shock(E, rho0, gamma, j, t)
    # grid clustered towards the shock (the density peak is steep there)
    s = np.linspace(0.0, 1.0, 400001)
    r = R * (1.0 - (1.0 - s) ** 2)
    rho, u, p = sedov_profile(E, rho0, gamma, j, t, r)
    e = 0.5 * rho * u * u + p / (gamma - 1.0)
    f = e * _area_factor(j) * r ** (j - 1)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(r)))


def _main():
    ok = True
    t0 = time.perf_counter()
    gamma = 1.4
    expect = {3: (1.0328, 1e-3), 2: (1.004, 2e-3), 1: (1.1, None)}
    print("Sedov-Taylor self-check, gamma = %.3g" % gamma)
    for j in (3, 2, 1):
        tc = time.perf_counter()
        x0 = sedov_xi0(gamma, j)
        tc = time.perf_counter() - tc
        ref, tol = expect[j]
        line = "  j=%d  xi0 = %.6f  alpha = %.6f  (table build %.3f s)" % (
            j, x0, sedov_alpha(gamma, j), tc)
        if tol is not None:
            good = abs(x0 - ref) < tol
            ok &= good
            line += "  ref %.4f tol %.0e %s" % (ref, tol, "OK" if good else "FAIL")
        else:
            line += "  (brief's rough guess ~%.2f; not asserted)" % ref
        print(line)

    print("Derivation check: reduced (energy-integral) vs full 3-variable ODEs, "
          "xi in [0.3, 1]")
    for j in (3, 2, 1):
        err = _full_system_check(gamma, j)
        good = err < 1e-7
        ok &= good
        print("  j=%d  max rel deviation %.2e %s" % (j, err, "OK" if good else "FAIL"))

    E, rho0, t = 2.5, 1.3, 0.7
    print("Energy integral and Rankine-Hugoniot jump (E=%g, rho0=%g, t=%g)"
          % (E, rho0, t))
    for g in (1.4, 5.0 / 3.0, 1.2):
        for j in (3, 2, 1):
            Eint = _energy_of_profile(E, rho0, g, j, t)
            eres = abs(Eint / E - 1.0)
            R, D = sedov_shock(E, rho0, g, j, t)
            rho, u, p = sedov_profile(E, rho0, g, j, t, np.array([R, R * 1.0000001]))
            rr = abs(rho[0] / (rho0 * (g + 1) / (g - 1)) - 1)
            ru = abs(u[0] / (2.0 / (g + 1) * D) - 1)
            rp = abs(p[0] / (2.0 / (g + 1) * rho0 * D * D) - 1)
            amb = rho[1] == rho0 and u[1] == 0 and p[1] == 0
            good = eres < 1e-3 and max(rr, ru, rp) < 1e-10 and amb
            ok &= good
            print("  gamma=%.4f j=%d  |E_int/E-1| = %.2e   RH rel.res rho %.1e "
                  "u %.1e p %.1e  %s" % (g, j, eres, rr, ru, rp,
                                         "OK" if good else "FAIL"))

    # centre behaviour and call timing
    rtest = np.linspace(0.0, 1.5, 200000)
    tc = time.perf_counter()
    rho, u, p = sedov_profile(1.0, 1.0, 1.4, 3, 1.0, rtest)
    tc = time.perf_counter() - tc
    finite = bool(np.all(np.isfinite(rho) & np.isfinite(u) & np.isfinite(p)))
    good = finite and tc < 0.5 and rho[0] == 0.0 and u[0] == 0.0 and p[0] > 0
    ok &= good
    print("sedov_profile on 200000 radii (cached table): %.4f s, finite=%s, "
          "centre rho=%g u=%g p/p_shock=%.4f  %s"
          % (tc, finite, rho[0], u[0],
             p[0] / (2.0 / 2.4 * sedov_shock(1.0, 1.0, 1.4, 3, 1.0)[1] ** 2),
             "OK" if good else "FAIL"))
    print("total self-check time %.2f s" % (time.perf_counter() - t0))
    print("ALL OK" if ok else "SOME CHECKS FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(_main())
