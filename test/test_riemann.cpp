// The acoustic contact solver (docs/method.md sec. 4) on known states, and its symmetry.
#include <catch2/catch.hpp>
#include <csph/riemann.h>
#include <cmath>

static void Solve(double Pl, double Ul, double Zl, double Pr, double Ur, double Zr, double &P, double &U)
{
  CsphContactState l{Pl, Ul, Zl}, r{Pr, Ur, Zr};
  CsphRiemannAcoustic(&l, &r, &P, &U);
}

TEST_CASE("acoustic solver: equal states, known numbers, wave relations", "[riemann]")
{
  double P, U;
  Solve(2.0, 0.3, 1.5, 2.0, 0.3, 4.0, P, U);
  CHECK(P == Approx(2.0).epsilon(1e-15));
  CHECK(U == Approx(0.3).epsilon(1e-15));
  // Zl = 1, Zr = 3, Pl = 1, Pr = 0.1, Ul = 0, Ur = 0: U* = 0.9/4, P* = (0.1 + 3)/4
  Solve(1.0, 0.0, 1.0, 0.1, 0.0, 3.0, P, U);
  CHECK(U == Approx(0.225).epsilon(1e-15));
  CHECK(P == Approx(0.775).epsilon(1e-15));
  // the acoustic solution sits on both wave curves: P* - P_l = -Z_l (U* - U_l), P* - P_r = Z_r (U* - U_r)
  const double Pl = 3.1, Ul = -0.4, Zl = 2.2, Pr = 0.7, Ur = 1.3, Zr = 0.6;
  Solve(Pl, Ul, Zl, Pr, Ur, Zr, P, U);
  CHECK(P - Pl == Approx(-Zl * (U - Ul)).epsilon(1e-14));
  CHECK(P - Pr == Approx(Zr * (U - Ur)).epsilon(1e-14));
}

TEST_CASE("acoustic solver is symmetric under exchange of the sides", "[riemann]")
{
  // seen from b, the line points the other way: swap l and r and negate velocities
  for (int k = 0; k < 50; k++) {
    const double Pl = 1 + 0.1 * k, Ul = 0.3 - 0.02 * k, Zl = 1 + 0.05 * k, Pr = 2 - 0.01 * k, Ur = -0.1 * k,
                 Zr = 3 - 0.04 * k;
    double P1, U1, P2, U2;
    Solve(Pl, Ul, Zl, Pr, Ur, Zr, P1, U1);
    Solve(Pr, -Ur, Zr, Pl, -Ul, Zl, P2, U2);
    CHECK(P2 == Approx(P1).epsilon(1e-14));
    CHECK(U2 == Approx(-U1).epsilon(1e-14).margin(1e-15));
  }
}

// Two-shock impedance (CsphShockImpedance): rho_l, rho_r, s and the states, then the acoustic
// formula with the returned secant impedances.
static void SolveShock(double rl, double Pl, double Ul, double Zl, double rr, double Pr, double Ur, double Zr, double s,
                       double &P, double &U)
{
  CsphContactState l{Pl, Ul, Zl}, r{Pr, Ur, Zr};
  CsphShockImpedance(&l, &r, rl, rr, s, s);
  CsphRiemannAcoustic(&l, &r, &P, &U);
}

TEST_CASE("two-shock impedance: strong-shock limits and the shock Hugoniot", "[riemann]")
{
  const double g = 5.0 / 3.0, s = 0.5 * (g + 1);
  double       P, U;
  // cold streams colliding at +-1 (Noh at the axis): U* = 0 and the strong-shock pressure of a
  // gamma-law gas, rho (gamma + 1)/2 u^2, exactly (the linear Us-up Hugoniot with s = (g+1)/2)
  SolveShock(1, 0, 1, 0, 1, 0, -1, 0, s, P, U);
  CHECK(U == Approx(0).margin(1e-14));
  CHECK(P == Approx(s).epsilon(1e-13));
  // a hot gas against a cold one at rest (Sedov's first contact): the impedance answers the
  // pressure jump; the converged state lies on both wave curves
  const double rl = 1, Pl = 1000, cl = std::sqrt(g * Pl / rl), rr = 1, Pr = 1e-6, cr = std::sqrt(g * Pr / rr);
  SolveShock(rl, Pl, 0, rl * cl, rr, Pr, 0, rr * cr, s, P, U);
  CHECK(P - Pl == Approx(-rl * cl * (U - 0)).epsilon(1e-12));    // left: rarefaction (acoustic)
  CHECK(P - Pr == Approx(rr * (cr + s * U) * U).epsilon(1e-12)); // right: shock, Us = c + s u
  // against the exact solution of this Riemann problem (scripts/csph_ref.py riemann_star:
  // P* = 445.62, U* = 18.282 for gamma = 5/3): the left rarefaction keeps the acoustic branch,
  // which overestimates its pressure drop; measured P* = 344 (-23 %), U* = 16.07 (-12 %), so the
  // bounds are 25 % and 15 %. The acoustic solver alone gives P* = 0.03 (a factor 1e4 low).
  CHECK(P == Approx(445.62).epsilon(0.25));
  CHECK(U == Approx(18.282).epsilon(0.15));
  CHECK(P > 340);
}

TEST_CASE("two-shock impedance is symmetric and reduces to the acoustic solver without shocks", "[riemann]")
{
  for (int k = 0; k < 50; k++) {
    const double rl = 1 + 0.02 * k, Pl = 1 + 0.3 * k, Ul = 0.3 - 0.05 * k, Zl = 1 + 0.05 * k, rr = 2 - 0.01 * k,
                 Pr = 2 - 0.02 * k, Ur = -0.1 * k, Zr = 3 - 0.04 * k;
    double P1, U1, P2, U2;
    SolveShock(rl, Pl, Ul, Zl, rr, Pr, Ur, Zr, 1.3, P1, U1);
    SolveShock(rr, Pr, -Ur, Zr, rl, Pl, -Ul, Zl, 1.3, P2, U2);
    CHECK(P2 == Approx(P1).epsilon(1e-12));
    CHECK(U2 == Approx(-U1).epsilon(1e-12).margin(1e-13));
  }
  // separating states: both waves are rarefactions, the acoustic answer is kept
  double Pa, Ua, Ps, Us;
  Solve(1.0, -0.5, 1.0, 1.0, 0.5, 2.0, Pa, Ua);
  SolveShock(1.0, 1.0, -0.5, 1.0, 1.0, 1.0, 0.5, 2.0, 1.3, Ps, Us);
  CHECK(Ps == Approx(Pa).epsilon(1e-14));
  CHECK(Us == Approx(Ua).epsilon(1e-14));
}
