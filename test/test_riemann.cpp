// The acoustic contact solver (method.md sec. 4) on known states, and its symmetry.
#include <catch2/catch.hpp>
#include <csph/riemann.h>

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
    const double Pl = 1 + 0.1 * k, Ul = 0.3 - 0.02 * k, Zl = 1 + 0.05 * k, Pr = 2 - 0.01 * k, Ur = -0.1 * k, Zr = 3 - 0.04 * k;
    double       P1, U1, P2, U2;
    Solve(Pl, Ul, Zl, Pr, Ur, Zr, P1, U1);
    Solve(Pr, -Ur, Zr, Pl, -Ul, Zl, P2, U2);
    CHECK(P2 == Approx(P1).epsilon(1e-14));
    CHECK(U2 == Approx(-U1).epsilon(1e-14).margin(1e-15));
  }
}
