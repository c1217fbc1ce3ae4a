// Unit tests of the small pieces: limiters, the EOS round trip, the guarded symmetric inverse,
// the self-image gradient law, the state layout, the field table, the deviatoric stress kinematics.
#include <csph/stress.h>
#include <csph/gauges.h>
#include <csph/kernel.h>
#include <csph/scene.h>
#include <catch2/catch.hpp>
#include "helpers.hpp"
#include <cmath>

TEST_CASE("limiters: zero at extrema, bounded by the data, symmetric, exact on linear data", "[units]")
{
  CsphLimiter l;
  for (const char *name : {"minmod", "vanleer", "mc"}) {
    REQUIRE(CsphLimiterFromName(PETSC_COMM_WORLD, name, &l) == 0);
    INFO(name);
    for (double d : {-2.0, -0.3, 0.0, 0.5, 1.0, 3.0})
      for (double D : {-1.5, -0.2, 0.0, 0.4, 1.0, 2.5}) {
        const double v = l.f(d, D);
        if (d * D <= 0) CHECK(v == 0.0); // an extremum: no slope (TVD)
        else {
          CHECK(v * D > 0);                                                         // same sign as the data
          CHECK(std::fabs(v) <= 2 * std::fmin(std::fabs(d), std::fabs(D)) + 1e-15); // the TVD region
          CHECK(l.f(-d, -D) == Approx(-v).epsilon(1e-15));                          // odd
        }
      }
    CHECK(l.f(0.7, 0.7) == Approx(0.7).epsilon(1e-15)); // linear data: the slope itself
  }
  CHECK(CsphLimiterFromName(PETSC_COMM_WORLD, "superbee", &l) == CSPH_ERR_INPUT);
}

TEST_CASE("stiffened-gas EOS: energy(rho, P) round trip, sound speed, its lowest pressure and shock slope", "[units]")
{
  PetscOptionsClear(nullptr);
  PetscOptionsInsertString(
    nullptr, "-csph_materials water,air -csph_material_water_eos stiffened -csph_material_water_gamma 4.4 "
             "-csph_material_water_pinf 6e8 -csph_material_air_gamma 1.4");
  CsphMaterials m;
  REQUIRE(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == 0);
  REQUIRE(m.nmat == 2);
  const double gamma[2] = {4.4, 1.4}, pinf[2] = {6e8, 0};
  for (int k = 0; k < 2; k++) {
    for (double rho : {1.0, 1000.0})
      for (double P : {1e5, 3e9}) {
        double e = m.mat[k].ops.energy(&m.mat[k], rho, P), P2, c;
        CsphMaterialEval(&m.mat[k], rho, e, &P2, &c);
        CHECK(P2 == Approx(P).epsilon(1e-14));
        CHECK(c == Approx(std::sqrt(gamma[k] * (P + pinf[k]) / rho)).epsilon(1e-14));
      }
    CHECK(m.pmin[k] == -pinf[k]);
    CHECK(m.shock_s[k] == Approx(0.5 * (gamma[k] + 1)).epsilon(1e-15)); // exact strong-shock limit
  }
  double P, c;
  CsphMaterialEval(&m.mat[1], 1.0, -1.0, &P, &c); // e < 0 for a gas: c^2 < 0, flagged
  CHECK(c == -1.0);
  // the pair table: MUSCL only within a material; the contact floor is the larger lowest pressure
  CHECK(m.pair[0 * CSPH_MAX_MATERIALS + 0].reconstruct);
  CHECK(!m.pair[0 * CSPH_MAX_MATERIALS + 1].reconstruct);
  CHECK(m.pair[0 * CSPH_MAX_MATERIALS + 1].pfloor == 0.0);
  CHECK(m.pair[0 * CSPH_MAX_MATERIALS + 0].pfloor == -6e8);
  CsphMaterialsDestroy(&m);
}

TEST_CASE("Tait EOS: P(rho0) = 0, c^2 = dP/drho by finite differences, tension capped at the cut-off", "[units]")
{
  PetscOptionsClear(nullptr);
  // liquid tin near its melting point (docs/materials.md): rho0 6980, n 7, B 6.05 GPa
  PetscOptionsInsertString(nullptr, "-csph_materials tin -csph_material_tin_eos tait -csph_material_tin_rho0 6980 "
                                    "-csph_material_tin_B 6.05e9 -csph_material_tin_n 7 -csph_material_tin_pcut -1e9");
  CsphMaterials m;
  REQUIRE(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == 0);
  double P, c, Pp, Pm, cc;
  CsphMaterialEval(&m.mat[0], 6980, 0, &P, &c);
  CHECK(P == 0.0);
  CHECK(c == Approx(std::sqrt(7 * 6.05e9 / 6980)).epsilon(1e-14)); // c0 = 2462 m/s
  for (double rho : {6900.0, 7200.0, 8000.0}) {
    const double h = 1e-4 * rho;
    CsphMaterialEval(&m.mat[0], rho + h, 0, &Pp, &cc);
    CsphMaterialEval(&m.mat[0], rho - h, 0, &Pm, &cc);
    CsphMaterialEval(&m.mat[0], rho, 123.0, &P, &c);           // barotropic: e does not matter
    CHECK(c * c == Approx((Pp - Pm) / (2 * h)).epsilon(1e-7)); // central difference error O(h^2)
  }
  CsphMaterialEval(&m.mat[0], 5000, 0, &P, &c);
  CHECK(P == -1e9);
  CHECK(m.pmin[0] == -1e9);
  CHECK(m.shock_s[0] == Approx(2.0)); // (1 + n)/4
  CsphMaterialsDestroy(&m);
}

TEST_CASE(
  "JWL EOS (TNT): the CJ point of its own data, c^2 by finite differences along an isentrope, energy round trip",
  "[units]")
{
  PetscOptionsClear(nullptr);
  PetscOptionsInsertString(nullptr, "-csph_materials tnt -csph_material_tnt_eos jwl"); // TNT defaults
  CsphMaterials m;
  REQUIRE(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == 0);
  // Rayleigh line from the unreacted charge (rho0 1630, at rest, e0 = E0/rho0 = 7.0e9/1630) with
  // D = 6930 m/s and P_CJ = 21 GPa (docs/materials.md): u = P/(rho0 D), rho = rho0 D/(D - u) and the
  // Hugoniot energy e0 + P (1/rho0 - 1/rho)/2. JWL must give back P_CJ there, and the CJ condition
  // c = D - u (the Rayleigh line tangent to the isentrope); measured -0.016 % and -0.017 %, so 0.1 %
  const double rho0 = 1630, D = 6930, Pcj = 21e9, u = Pcj / (rho0 * D), rho = rho0 * D / (D - u);
  const double e = 7.0e9 / rho0 + 0.5 * Pcj * (1 / rho0 - 1 / rho);
  double       P, c, Pp, Pm, cc;
  CsphMaterialEval(&m.mat[0], rho, e, &P, &c);
  CHECK(P == Approx(Pcj).epsilon(1e-3));
  CHECK(c == Approx(D - u).epsilon(1e-3));
  // c^2 = dP/drho along de = P/rho^2 drho, at the CJ state and expanded to 1/10 of rho0
  for (double r : {rho, 1630.0, 163.0}) {
    const double ee = r == rho ? e : 3e6, h = 1e-4 * r;
    CsphMaterialEval(&m.mat[0], r, ee, &P, &c);
    CsphMaterialEval(&m.mat[0], r + h, ee + P / (r * r) * h, &Pp, &cc);
    CsphMaterialEval(&m.mat[0], r - h, ee - P / (r * r) * h, &Pm, &cc);
    CHECK(c * c == Approx((Pp - Pm) / (2 * h)).epsilon(1e-6)); // central difference error O(h^2)
    CHECK(m.mat[0].ops.energy(&m.mat[0], r, P) == Approx(ee).epsilon(1e-12));
  }
  // far expanded the products are an ideal gas of gamma = 1 + omega: P -> omega rho e
  CsphMaterialEval(&m.mat[0], 1.0, 1e6, &P, &c);
  CHECK(P == Approx(0.3 * 1.0 * 1e6).epsilon(1e-9));
  CHECK(m.pmin[0] == 0.0);
  CHECK(m.shock_s[0] == Approx(1.15)); // (gamma + 1)/2
  CsphMaterialsDestroy(&m);
}

TEST_CASE("Mie-Grueneisen EOS: Hugoniot points, c^2 along an isentrope by finite differences, tension cap", "[units]")
{
  PetscOptionsClear(nullptr);
  // PMMA, linear Us-Up fit (Marsh 1980, docs/materials.md): rho0 1186, c0 2600, s 1.52, Gamma0 0.97
  PetscOptionsInsertString(nullptr,
                           "-csph_materials pmma -csph_material_pmma_eos miegruneisen "
                           "-csph_material_pmma_rho0 1186 -csph_material_pmma_c0 2600 -csph_material_pmma_s 1.52 "
                           "-csph_material_pmma_Gamma0 0.97 -csph_material_pmma_pcut -1e9");
  CsphMaterials m;
  REQUIRE(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == 0);
  const CsphMaterial *pm = &m.mat[0];
  double              P, c, Pp, Pm, cc;
  CsphMaterialEval(pm, 1186, 0, &P, &c);
  CHECK(P == 0.0);
  CHECK(c == Approx(2600).epsilon(1e-14)); // the bulk sound speed at rest
  // a shock from rest with particle speed up: Us = c0 + s up, rho = rho0 Us/(Us - up), P = rho0 Us up,
  // e = up^2/2 (Rankine-Hugoniot); the EOS reproduces it to round-off
  for (double up : {100.0, 1000.0, 2000.0}) {
    const double Us = 2600 + 1.52 * up, rho = 1186 * Us / (Us - up);
    CsphMaterialEval(pm, rho, 0.5 * up * up, &P, &c);
    CHECK(P == Approx(1186 * Us * up).epsilon(1e-12));
  }
  // c^2 = dP/drho along an isentrope (de = P/rho^2 drho), central differences: error O(h^2)
  for (double rho : {1150.0, 1500.0, 2000.0})
    for (double e : {0.0, 1e5, 1e6}) {
      CsphMaterialEval(pm, rho, e, &P, &c);
      const double h = 1e-5 * rho, de = P / (rho * rho) * h;
      CsphMaterialEval(pm, rho + h, e + de, &Pp, &cc);
      CsphMaterialEval(pm, rho - h, e - de, &Pm, &cc);
      CHECK(c * c == Approx((Pp - Pm) / (2 * h)).epsilon(1e-7));
      CsphMaterialEval(pm, rho, pm->ops.energy(pm, rho, P), &Pp, &cc);
      CHECK(Pp == Approx(P).epsilon(1e-12)); // energy(rho, P) round trip
    }
  // the tension and compression branches join at rho0 with the same slope c0^2 (one-sided differences)
  const double h0 = 1e-6 * 1186;
  CsphMaterialEval(pm, 1186 + h0, 0, &Pp, &cc);
  CsphMaterialEval(pm, 1186 - h0, 0, &Pm, &cc);
  CHECK(Pp / h0 == Approx(2600.0 * 2600.0).epsilon(1e-5));
  CHECK(-Pm / h0 == Approx(2600.0 * 2600.0).epsilon(1e-5));
  // past eta_max = 0.9/s the reference continues along its tangent: P continuous there
  const double rmax = 1186 / (1 - 0.9 / 1.52);
  CsphMaterialEval(pm, rmax * (1 - 1e-9), 0, &Pm, &cc);
  CsphMaterialEval(pm, rmax * (1 + 1e-9), 0, &Pp, &cc);
  CHECK(Pp == Approx(Pm).epsilon(1e-6));
  CHECK(cc > 0);
  CsphMaterialEval(pm, 900, 0, &P, &c); // tension below the spall pressure: held at the cut-off
  CHECK(P == -1e9);
  CHECK(c == 2600.0); // a held state's sound speed is c0
  // a strong hot expansion (the perforation splash): held, admissible, c = c0 (the formula gives c^2 < 0)
  CsphMaterialEval(pm, 276, 2.9e7, &P, &c);
  CHECK(P == -1e9);
  CHECK(c == 2600.0);
  CHECK(m.pmin[0] == -1e9);
  CHECK(m.shock_s[0] == Approx(1.52)); // the material's own Hugoniot slope for the two-shock impedance
  CsphMaterialsDestroy(&m);
}

TEST_CASE("deviatoric stress: Jaumann rotation of a rigidly spinning stressed body, rates, radial return",
          "[units][stress]")
{
  // a rigid rotation U = (Om z, -Om r) (planar r-z, so no hoop rate): the body and its stress turn by
  // R(t) = [[cos, sin], [-sin, cos]](Om t); the Jaumann rate must give S(t) = R S0 R^T (RK4, dt small)
  const double Om = 3.0, G = 2.0, g[4] = {0, Om, -Om, 0}, T = M_PI / (3 * Om);
  double       S[3] = {1.0, 0.4, -0.3}, S0[3] = {1.0, 0.4, -0.3};
  StressRK4(G, S, g, T, 2000);
  const double cs = std::cos(Om * T), sn = std::sin(Om * T);
  const double R[2][2] = {{cs, sn}, {-sn, cs}}, M[2][2] = {{S0[0], S0[1]}, {S0[1], S0[2]}};
  double       E[2][2] = {{0, 0}, {0, 0}};
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      for (int k = 0; k < 2; k++)
        for (int l = 0; l < 2; l++) E[i][j] += R[i][k] * M[k][l] * R[j][l];
  CHECK(S[CSPH_S_RR] == Approx(E[0][0]).margin(1e-12)); // RK4 error (Om dt)^4 ~ 1e-15
  CHECK(S[CSPH_S_RZ] == Approx(E[0][1]).margin(1e-12));
  CHECK(S[CSPH_S_ZZ] == Approx(E[1][1]).margin(1e-12));
  CHECK(CsphVonMises(S) == Approx(CsphVonMises(S0)).epsilon(1e-12)); // a rotation does not load
  // deviatoric: with hoop rate c the three diagonal rates sum to zero, each 2G (D_ii - tr/3)
  const double a = 0.7, b = -0.2, c = 0.5, gd[4] = {a, 0, 0, b}, zero[3] = {0, 0, 0};
  double       dS[3];
  CsphStressRate(G, zero, gd, c, dS);
  CHECK(dS[CSPH_S_RR] == Approx(2 * G * (a - (a + b + c) / 3)).epsilon(1e-15));
  CHECK(dS[CSPH_S_ZZ] == Approx(2 * G * (b - (a + b + c) / 3)).epsilon(1e-15));
  CHECK(-(dS[CSPH_S_RR] + dS[CSPH_S_ZZ]) == Approx(2 * G * (c - (a + b + c) / 3)).epsilon(1e-14));
  CHECK(dS[CSPH_S_RZ] == 0.0);
  // radial return: pure shear S_rz = tau yields at tau = Y/sqrt(3); above it, back on the surface,
  // direction kept, plastic strain increment (sigma_eq - Y)/(3G); below it, untouched
  const double Y = 0.33, tau = 0.3;
  double       P[3] = {0, tau, 0};
  const double dep  = CsphRadialReturn(G, Y, P);
  CHECK(CsphVonMises(P) == Approx(Y).epsilon(1e-14));
  CHECK(P[CSPH_S_RZ] == Approx(Y / std::sqrt(3.0)).epsilon(1e-14));
  CHECK(dep == Approx((std::sqrt(3.0) * tau - Y) / (3 * G)).epsilon(1e-14));
  double Q[3] = {0.1, -0.05, 0.02};
  CHECK(CsphRadialReturn(G, Y, Q) == 0.0);
  CHECK((Q[0] == 0.1 && Q[1] == -0.05 && Q[2] == 0.02));
  // uniaxial strain (dU^r/dr = rate, plane strain) loads S_rr = (4/3) G eps until sigma_eq = Y; the
  // plateau is the deviator at the Hugoniot elastic limit, S_rr = 2Y/3, S_zz = S_tt = -Y/3
  double       U[3]  = {0, 0, 0};
  const double gu[4] = {1.0, 0, 0, 0};
  for (int k = 0; k < 1000; k++) {
    CsphStressRate(G, U, gu, 0.0, dS);
    for (int c2 = 0; c2 < 3; c2++) U[c2] += 1e-3 * dS[c2];
    CsphRadialReturn(G, Y, U);
  }
  CHECK(U[CSPH_S_RR] == Approx(2 * Y / 3).epsilon(1e-14));
  CHECK(U[CSPH_S_ZZ] == Approx(-Y / 3).epsilon(1e-14));
}

// L = R diag(l1, l2) R^T
static void SymFromEig(double l1, double l2, double th, PetscReal L[3])
{
  const double c = std::cos(th), s = std::sin(th);
  L[0] = l1 * c * c + l2 * s * s;
  L[1] = (l1 - l2) * c * s;
  L[2] = l1 * s * s + l2 * c * c;
}

TEST_CASE("guarded symmetric inverse: exact above the guard, eigenvalues raised to it below", "[units]")
{
  for (double th : {0.0, 0.3, 1.1, 2.0}) {
    PetscReal L[3], Li[3], ref[3];
    SymFromEig(1.3, 0.6, th, L); // both eigenvalues above emin = 0.25: the plain inverse
    CsphSymInverseClamped(L, 0.25, Li);
    SymFromEig(1 / 1.3, 1 / 0.6, th, ref);
    for (int k = 0; k < 3; k++) CHECK(Li[k] == Approx(ref[k]).margin(1e-14));
    SymFromEig(1.3, 0.05, th, L); // the small one (a free surface) raised to 0.25 along its eigenvector
    CsphSymInverseClamped(L, 0.25, Li);
    SymFromEig(1 / 1.3, 1 / 0.25, th, ref);
    for (int k = 0; k < 3; k++) CHECK(Li[k] == Approx(ref[k]).margin(1e-13));
    SymFromEig(0.1, 0.05, th, L); // both below: emin I
    CsphSymInverseClamped(L, 0.25, Li);
    CHECK(Li[0] == Approx(4).epsilon(1e-14));
    CHECK(Li[1] == Approx(0).margin(1e-14));
    CHECK(Li[2] == Approx(4).epsilon(1e-14));
  }
}

TEST_CASE("self-image gradient: plain above the peak, continuous there, growing as q_peak/q below", "[units]")
{
  for (const char *name : {"cubic", "wendland2"}) {
    CsphKernel k;
    REQUIRE(CsphKernelFromName(PETSC_COMM_WORLD, name, &k) == 0);
    const double h = 0.7, qp = CsphKernelQPeak(k.type);
    INFO(name);
    for (double q : {1.0, 1.5, 1.9})
      CHECK(CsphKernelGradSelfImage(k.type, k.sigma, q * h, h) == CsphKernelGrad(k.type, k.sigma, q * h, h));
    const double peak = CsphKernelGrad(k.type, k.sigma, qp * h, h);
    CHECK(CsphKernelGradSelfImage(k.type, k.sigma, qp * h * (1 - 1e-9), h) == Approx(peak).epsilon(1e-8));
    for (double q : {0.5 * qp, 0.1 * qp, 1e-3 * qp})
      CHECK(CsphKernelGradSelfImage(k.type, k.sigma, q * h, h) == Approx(peak * qp / q).epsilon(1e-13));
    // the plain kernel's |W'| is largest at q_peak (the law continues it from there)
    for (double q = 0.02; q < 2; q += 0.02)
      CHECK(std::fabs(CsphKernelGrad(k.type, k.sigma, q * h, h)) <= std::fabs(peak) * (1 + 1e-12));
  }
}

TEST_CASE("state layout: a gas run carries position, velocity, eps, energy only; tolerances per unit", "[units]")
{
  CsphStateLayout L;
  REQUIRE(CsphStateLayoutSetUp(&L, CSPH_ENERGY_TOTAL, nullptr) == 0);
  CHECK(L.bs == 2 * CSPH_DIM + 2);
  CHECK(L.stress == -1);
  CHECK(L.plastic == -1);
  CsphStateNeeds needs = {CSPH_NSYM, PETSC_TRUE};
  REQUIRE(CsphStateLayoutSetUp(&L, CSPH_ENERGY_INTERNAL, &needs) == 0);
  CHECK(L.bs == 2 * CSPH_DIM + 2 + CSPH_NSYM + 1);
  CHECK(L.stress == 2 * CSPH_DIM + 2);
  Vec va, vr;
  VecCreateSeq(PETSC_COMM_SELF, 2 * L.bs, &va);
  VecDuplicate(va, &vr);
  const CsphScales s = {1e-3, 5e3, 1e11}; // mm, km/s, 100 GPa
  REQUIRE(CsphStateTolerances(&L, &s, 1e-4, 1e-5, va, vr) == 0);
  const PetscScalar *a;
  VecGetArrayRead(va, &a);
  CHECK(a[L.bs + L.x] == Approx(1e-7));     // metres
  CHECK(a[L.u + 1] == Approx(0.5));         // m/s
  CHECK(a[L.eps] == Approx(1e-4));          // dimensionless
  CHECK(a[L.E] == Approx(1e-4 * 25e6));     // J/kg
  CHECK(a[L.bs + L.stress] == Approx(1e7)); // Pa
  VecRestoreArrayRead(va, &a);
  VecDestroy(&va);
  VecDestroy(&vr);
}

TEST_CASE("field table: the swarm fields come first, every snapshot field is in the XDMF", "[units]")
{
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS; f++) CHECK(CsphFields[f].source == CSPH_AT_SWARM);
  for (PetscInt f = CSPH_NSWARMFIELDS; f < CsphNFields; f++) CHECK(CsphFields[f].source != CSPH_AT_SWARM);
  CHECK(std::string(CsphFields[CSPH_FLD_ID].name) == "id");
  // every halo constant has an array in CsphConstants
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS; f++)
    if (CsphFields[f].flags & CSPH_FIELD_F_HALO) CHECK(CsphConstantsOffset[f] > 0);
  // mirror parities: a vector flips component k, a symmetric tensor its off-diagonal k entries
  PetscReal v[CSPH_DIM] = {1, 2}, t[CSPH_NSYM] = {1, 2, 3};
  CsphParityReflect(CSPH_PARITY_VECTOR, 0, v);
  CHECK(v[0] == -1);
  CHECK(v[1] == 2);
  CsphParityReflect(CSPH_PARITY_SYMTENSOR, 1, t);
  CHECK(t[0] == 1);
  CHECK(t[1] == -2);
  CHECK(t[2] == 3);
}

TEST_CASE("density diagnostic: zero on a uniform lattice, the deficit of an evolved density that is too low",
          "[units][diagnostic]")
{
  // the kernel sum of the neighbours' volumes, over the square lattice's own sum s_L, is 1 where the
  // evolved densities tile the lattice (to round-off); with every eps raised by ln(4/3) the evolved
  // density is 25 % low and the diagnostic must say so, to the lattice quadrature at the grown
  // h = 1.35 sqrt(4/3) = 1.56 spacings against s_L at 1.35 (measured 1.8e-3)
  CsphSim *sim = MakeSim(
    " -csph_materials gas -csph_progress 0 -csph_geometry planar -csph_dx 0.02 -csph_domain 0,0.4,0,0.4"
    " -csph_bc_xlo periodic -csph_bc_xhi periodic -csph_bc_ylo periodic -csph_bc_yhi periodic"
    " -csph_nbodies 1 -csph_body0_box 0,0.4,0,0.4 -csph_body0_rho 1 -csph_body0_p 1");
  REQUIRE(sim);
  for (double shift : {0.0, std::log(4.0 / 3.0)}) {
    State       s = GetState(sim);
    const Slots S(sim);
    for (PetscInt i = 0; i < s.n; i++) s.x[i * S.bs + S.eps] = shift;
    std::vector<PetscReal> own(s.n + 1);
    std::vector<PetscBool> interior(s.n + 1);
    REQUIRE(CsphRHSOwnDensity(&sim->rhs, s.x, own.data(), interior.data()) == 0);
    double worst = 0;
    for (PetscInt i = 0; i < s.n; i++) {
      CHECK(interior[i]); // a periodic box has no surface
      worst = std::fmax(worst, std::fabs(Rec(sim, i).rho / own[i] - 1.0 - (shift > 0 ? -0.25 : 0.0)));
    }
    RestoreState(sim, s);
    INFO("eps shift " << shift << ": largest deviation of rho/rho_own - 1 from the expected " << worst);
    CHECK(worst < (shift > 0 ? 2e-3 : 1e-12));
  }
  CsphSimDestroy(&sim);
}

TEST_CASE("P-alpha sand: elastic line, crush curve from its formula, elastic unloading, no tension", "[units]")
{
  PetscOptionsClear(nullptr);
  PetscOptionsInsertString(nullptr,
                           "-csph_materials sand -csph_material_sand_eos p_alpha"); // src/eos/palpha.c defaults
  CsphMaterials m;
  REQUIRE(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == 0);
  REQUIRE(m.mat[0].ops.compaction);
  CsphStateNeeds needs;
  CsphMaterialsStateNeeds(&m, &needs);
  CHECK(needs.compaction); // the state carries the history
  const CsphMaterial *s    = &m.mat[0];
  const double        rho0 = 1674, rhos = 2641, cs = 3723, ce = 265, pe = 1e6, ps = 5e8, n = 3;
  const double        Ks = rhos * cs * cs, rhoe = rho0 + pe / (ce * ce), ae = rhos * (1 + pe / Ks) / rhoe;
  auto                Eval = [&](double rho, double rmax, double *P, double *c) {
    PetscInt zero = 0;
    double   e    = 0;
    s->ops.eval(s, 1, &zero, &rho, &e, &rmax, P, c);
  };
  double P, c;
  Eval(1680, 1680, &P, &c); // the elastic line (up to rho_e = 1688.2)
  CHECK(P == Approx(ce * ce * 6).epsilon(1e-12));
  CHECK(c == Approx(ce).epsilon(1e-14));
  // the crush curve: the density its formula gives at P0 must give back P0 (the code inverts it
  // from a table and Newton steps: exact to round-off), and the sound speed interpolated in alpha
  for (double P0 : {2e6, 3e7, 1.5e8, 4.9e8}) {
    const double a = 1 + (ae - 1) * std::pow((ps - P0) / (ps - pe), n), rho = rhos * (1 + P0 / Ks) / a;
    Eval(rho, rho0, &P, &c);
    CHECK(P == Approx(P0).epsilon(1e-12));
    const double cu = cs + (ce - cs) * (a - 1) / (ae - 1);
    CHECK(c == Approx(cu).epsilon(1e-12));
    // unloading from there: along c_u^2 down to zero, never into tension; reloading below rho_max too
    double Pu, cc;
    Eval(rho - 1.0, rho, &Pu, &cc);
    CHECK(Pu == Approx(std::fmax(P0 - cu * cu, 0.0)).epsilon(1e-12));
    CHECK(cc == Approx(cu).epsilon(1e-12));
    Eval(0.95 * rho0, rho, &Pu, &cc);
    CHECK(Pu == 0.0);
  }
  Eval(rhos * (1 + 6e8 / Ks), rho0, &P, &c); // beyond full compaction: the grains
  CHECK(P == Approx(6e8).epsilon(1e-12));
  CHECK(c == Approx(cs).epsilon(1e-12));
  CHECK(m.pmin[0] == 0.0);
  CsphMaterialsDestroy(&m);
  PetscOptionsClear(nullptr);
  PetscOptionsInsertString(nullptr,
                           "-csph_materials sand -csph_material_sand_eos p_alpha -csph_material_sand_p_solid 1e5");
  CHECK(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == CSPH_ERR_INPUT); // full compaction below the crush
}

TEST_CASE("Drucker-Prager yield: the Mohr-Coulomb compression meridian, none at P <= 0, G from the Poisson ratio",
          "[solid][units]")
{
  PetscOptionsClear(nullptr);
  PetscOptionsInsertString(nullptr,
                           "-csph_materials sand -csph_material_sand_eos p_alpha -csph_material_sand_strength "
                           "drucker_prager -csph_material_sand_friction_angle 30 -csph_material_sand_poisson 0.25 "
                           "-csph_material_sand_cohesion 1e4 -csph_material_sand_yield_max 1e8");
  CsphMaterials m;
  REQUIRE(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == 0);
  const CsphStrength *s = &m.strength[0];
  REQUIRE(s->ops.moduli);
  CHECK(s->ops.plastic);
  PetscReal         G, Y;
  CsphStrengthState q = {1674, 0, 0, 0, 1e6, 3e9};
  s->ops.moduli(s, &q, &G, &Y);
  // phi = 30 degrees: B = 6 sin/(3 - sin) = 1.2, A = 6 k cos/(3 - sin) = 1.2 sqrt(3) k; nu = 1/4: G = 3K/5
  CHECK(Y == Approx(1.2e6 + 1.2 * std::sqrt(3.0) * 1e4).epsilon(1e-12));
  CHECK(G == Approx(1.8e9).epsilon(1e-12));
  q.P = -5e5; // tension: the cohesion only
  s->ops.moduli(s, &q, &G, &Y);
  CHECK(Y == Approx(1.2 * std::sqrt(3.0) * 1e4).epsilon(1e-12));
  q.P = 1e9; // the cap
  s->ops.moduli(s, &q, &G, &Y);
  CHECK(Y == 1e8);
  CsphMaterialsDestroy(&m);
  PetscOptionsClear(nullptr);
  PetscOptionsInsertString(nullptr, "-csph_materials sand -csph_material_sand_eos p_alpha -csph_material_sand_strength "
                                    "drucker_prager -csph_material_sand_poisson 0.25");
  CHECK(CsphMaterialsSetFromOptions(PETSC_COMM_WORLD, 0.0, &m) == CSPH_ERR_INPUT); // a sand names its friction angle
}

TEST_CASE("a gauge's positive phase is the one that holds the peak, not the noise before it", "[units][gauges]")
{
  // Readings every 1e-3: noise of +-2 (the lattice's, above the old 1e-3-of-ambient start) until t = 1,
  // then a triangular pulse rising from 0 to 100 over [1, 1.1] and falling to 0 at 2, then to -10 at 2.1.
  // Exact: peak 100 at 1.1, arrival (half the peak) 1.05, impulse 100 x 1 / 2 = 50, end 2; the trapezoids
  // and the linear crossings are exact on this piecewise-linear record (to round-off).
  CsphGauges g;
  PetscMemzero(&g, sizeof(g));
  g.n = 1;
  std::vector<double> t, op;
  for (int k = 0; k <= 3000; k++) {
    const double tk = 1e-3 * k;
    const double p  = k < 1000    ? 2.0 * std::sin(37.0 * k)
                      : k <= 1100 ? 1000 * (tk - 1)
                      : k <= 2000 ? 100 * (2 - tk) / 0.9
                                  : -100 * std::fmin(tk - 2, 0.1);
    t.push_back(tk);
    op.push_back(p);
  }
  g.nrec = g.cap           = (PetscInt)t.size();
  g.t                      = t.data();
  g.op                     = op.data();
  const CsphGaugeSummary s = CsphGaugesSummarise(&g, 0);
  CHECK(s.peak == Approx(100).epsilon(1e-9));
  CHECK(s.tpeak == Approx(1.1).margin(1e-9));
  CHECK(s.arrival == Approx(1.05).margin(1e-9));
  CHECK(s.impulse == Approx(50).epsilon(1e-9));
  CHECK(s.end == Approx(2.0).margin(1e-9));
  // a record that ends inside the phase: no end, the impulse up to the last reading
  g.nrec                    = 1500;
  const CsphGaugeSummary s2 = CsphGaugesSummarise(&g, 0);
  CHECK(s2.end == -1);
  CHECK(s2.impulse < 50);
}

TEST_CASE("a gauge reads the Shepard sum or the nearest particle, and a far particle of large h and volume weighs "
          "only in the sum",
          "[units][gauges]")
{
  // Planar 2-D records (r = 1): four air particles of spacing 0.01 around the gauge at (0, 0), the nearest two at
  // the same distance (0.004, a tie: their mean is read), h = 0.0135; and one expanded particle 0.05 away with
  // h = 0.05 and 100 times the volume (a fireball's, which reaches the gauge with its own support of 0.135).
  CsphKernel k;
  REQUIRE(CsphKernelFromName(PETSC_COMM_WORLD, "cubic", &k) == 0);
  std::vector<CsphPart> rec(5);
  const double          xs[5][2] = {{0.004, 0}, {-0.004, 0}, {0.014, 0}, {-0.014, 0}, {0.05, 0}};
  const double          P[5]     = {2.0, 4.0, 1.0, 1.0, 50.0};
  for (int b = 0; b < 5; b++) {
    PetscMemzero(&rec[b], sizeof(CsphPart));
    rec[b].x[0] = xs[b][0];
    rec[b].x[1] = xs[b][1];
    rec[b].P    = P[b];
    rec[b].h    = b < 4 ? 0.0135 : 0.05;
    rec[b].V    = b < 4 ? 1e-4 : 1e-2;
    rec[b].r    = 1.0;
  }
  for (CsphGaugeReading reading : {CSPH_GAUGE_SHEPARD, CSPH_GAUGE_NEAREST}) {
    CsphGauges g;
    PetscMemzero(&g, sizeof(g));
    g.n       = 1;
    g.reading = reading;
    g.p0_opt  = 0.0;
    REQUIRE(CsphGaugesRecord(&g, PETSC_COMM_SELF, &k, 5, rec.data(), 0.0) == 0);
    if (reading == CSPH_GAUGE_NEAREST) CHECK(g.op[0] == Approx(3.0).epsilon(1e-15)); // the tie's mean, exactly
    else {
      // the sum by hand: sum A P W / sum A W with each particle's own h
      double s = 0, w = 0;
      for (int b = 0; b < 5; b++) {
        const double wb = rec[b].V * CsphKernelW(&k, std::fabs(xs[b][0]) / rec[b].h, rec[b].h);
        s += wb * P[b];
        w += wb;
      }
      CHECK(g.op[0] == Approx(s / w).epsilon(1e-14));
      CHECK(g.op[0] > 10.0); // the far particle dominates the sum (24.0, against the local 1-4)
    }
    CsphGaugesDestroy(&g);
  }
}

// The graded lattice's shells (docs/method-notes.md 14) square and round: x,y,R0 against x,y,R0,R1,R2 on the
// full plane, a core of 20 x 20 spacings per quadrant, shells growing 1/20 beyond, the box on the edge of the
// 37th grown shell. Round shells keep every shell's count and every point's area, so the two lattices hold the
// same points and areas; the round one's area follows |x| (the square one's |x|_inf: twice as large on the axis
// as on the diagonal at the same |x|).
TEST_CASE("graded lattice: round shells keep the count and areas, their areas follow the distance", "[units][graded]")
{
  const double R0 = 0.2, B = R0 * std::pow(1.05, 37), a = 1.05;
  double       ratio[2], sum[2], dev[2], core[2];
  PetscInt     count[2];
  for (int round = 0; round < 2; round++) {
    CsphBody b = {};
    b.shape    = CSPH_SHAPE_RECT;
    b.box[0] = b.box[2] = -B, b.box[1] = b.box[3] = B;
    b.dx       = 0.01;
    b.grade[2] = R0, b.grade[3] = round ? 0.5 : 0, b.grade[4] = round ? 0.9 : 0;
    PetscInt   n;
    PetscReal *p;
    REQUIRE(CsphBodyLattice(&b, CSPH_LATTICE_SQUARE, &n, &p) == 0);
    count[round] = n, sum[round] = 0, ratio[round] = 1, dev[round] = core[round] = 0;
    for (PetscInt i = 0; i < n; i++) sum[round] += p[3 * i + 2];
    // largest area ratio among points within half a shell of the same |x|, past R0 and short of R1 (round shells)
    for (PetscInt i = 0; i < n; i++) {
      const double ri = std::hypot(p[3 * i], p[3 * i + 1]);
      if (ri < 1.3 * R0 || ri > 0.5) continue;
      for (PetscInt j = 0; j < n; j++) {
        const double rj = std::hypot(p[3 * j], p[3 * j + 1]);
        if (std::fabs(rj - ri) < 0.5 * (a - 1) * ri)
          ratio[round] = std::fmax(ratio[round], p[3 * j + 2] / p[3 * i + 2]);
      }
    }
    // the kernel sum sum_b A_b W_ab (cubic, h = 1.35 sqrt(A_a)) of the points within |x| < 0.8: the points sit where
    // their areas say
    for (PetscInt i = 0; i < n; i++) {
      const double r = std::hypot(p[3 * i], p[3 * i + 1]);
      if (r < 2 * b.dx || r > 0.8) continue; // the innermost shell: four points 0.8 dx apart on the round lattice
      const double h = 1.35 * std::sqrt(p[3 * i + 2]);
      double       s = 0;
      for (PetscInt j = 0; j < n; j++) {
        const double q = std::hypot(p[3 * j] - p[3 * i], p[3 * j + 1] - p[3 * i + 1]) / h;
        if (q < 2) s += p[3 * j + 2] * 10 / (7 * M_PI * h * h) * CsphCubicW(q);
      }
      dev[round] = std::fmax(dev[round], std::fabs(s - 1));
      if (r < 0.56) core[round] = std::fmax(core[round], std::fabs(s - 1));
    }
    PetscFree(p);
  }
  PetscPrintf(
    PETSC_COMM_WORLD,
    "graded lattice: %" PetscInt_FMT " and %" PetscInt_FMT " points, areas %.15g and %.15g of %.15g; area ratio "
    "at one |x| %.4f (square) %.4f (round); largest |kernel sum - 1| %.2e (square) %.2e (round), within |x| < 0.56 "
    "%.2e %.2e\n",
    count[0], count[1], sum[0], sum[1], 4 * B * B, ratio[0], ratio[1], dev[0], dev[1], core[0], core[1]);
  CHECK(count[1] == count[0]);
  CHECK(std::fabs(sum[0] / (4 * B * B) - 1) < 1e-13);
  CHECK(std::fabs(sum[1] / (4 * B * B) - 1) < 1e-13);
  CHECK(ratio[0] > 1.8);           // the square shells: (sqrt 2)^2 between axis and diagonal
  CHECK(ratio[1] < a * a * 1.001); // round: at most the growth across the two shells within half a shell
  // measured 5.44e-3 (square) and 1.22e-2 (round, the largest in the ramp back to square; 7.3e-3 on the round
  // shells); a point a tenth of a spacing off its place moves its neighbours' sums by ~4 % (|dW/dq| ~ 0.75 sigma)
  CHECK(dev[0] < 6e-3);
  CHECK(dev[1] < 1.5e-2);
}
