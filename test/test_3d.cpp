// The 3-D Cartesian build (issue 14): the same sources compiled with CSPH_DIM = 3 (csph3d), checked
// for what the 2-D tests check: the 3-D Jaumann rate and radial return, uniform states at rest
// (walls on all six faces, periodic sides, a stressed solid), corrected gradients exact for
// linear fields, and total momentum and energy conserved to round-off per RHS (gas and solid,
// every variant). Built into csph_tests3d, linked with the csph3d library.
#include <catch2/catch.hpp>
#include "helpers.hpp"
#include <csph/stress.h>
#include <cmath>

static_assert(CSPH_DIM == 3, "test_3d.cpp is the 3-D build's test");

static const char *kVariants[] = {
  " -csph_reconstruction none -csph_correction none", " -csph_reconstruction muscl -csph_correction none",
  " -csph_reconstruction none -csph_correction kgc", " -csph_reconstruction muscl -csph_correction kgc"};

static std::string Solid(const char *strength)
{
  return SolidOptions(strength);
}
static const char *kGas = " -csph_materials gas -csph_material_gas_gamma 1.4 -csph_progress 0";

static double GlobalMax(double v)
{
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return v;
}

static double MaxRate(CsphSim *sim)
{
  return MaxRateTimesH(sim);
}

// a box [0,0.3] x [0,0.2] x [0,0.2] filled at dx 0.025 with the given sides
static std::string Box(const char *bcx, const char *bcy, const char *bcz)
{
  return std::string(" -csph_dx 0.025 -csph_domain 0,0.3,0,0.2,0,0.2 -csph_bc_xlo ") + bcx + " -csph_bc_xhi " + bcx +
         " -csph_bc_ylo " + bcy + " -csph_bc_yhi " + bcy + " -csph_bc_zlo " + bcz + " -csph_bc_zhi " + bcz +
         " -csph_nbodies 1 -csph_body0_box 0,0.3,0,0.2,0,0.2 -csph_body0_rho 1";
}

// S = R S0 R^T, R the rotation by angle |w| t about w (Rodrigues)
static void Rotate(const double w[3], double t, const double S0[3][3], double S[3][3])
{
  const double th = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * t;
  double       n[3], K[3][3], R[3][3];
  for (int i = 0; i < 3; i++) n[i] = w[i] * t / th;
  const double k[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      K[i][j] = 0;
      for (int q = 0; q < 3; q++) K[i][j] += k[i][q] * k[q][j];
    }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R[i][j] = (i == j) + std::sin(th) * k[i][j] + (1 - std::cos(th)) * K[i][j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      S[i][j] = 0;
      for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++) S[i][j] += R[i][p] * S0[p][q] * R[j][q];
    }
}

TEST_CASE("3-D deviatoric stress: Jaumann rotation about a general axis, deviatoric rates, radial return", "[units]")
{
  // a rigid spin U = w x X: g_ij = dU_i/dx_j = eps_ikj w_k; the Jaumann rate turns S with the body
  const double w[3] = {0.3, -0.5, 0.8}, G = 2.0, T = 1.7;
  double       g[9] = {0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0};
  double       S[6] = {1.0, 0.4, -0.2, -0.3, 0.25, -0.7}, S0m[3][3], E[3][3];
  for (int k = 0; k < 6; k++) S0m[CsphSymRow(k)][CsphSymCol(k)] = S0m[CsphSymCol(k)][CsphSymRow(k)] = S[k];
  const double vm0 = CsphVonMises(S);
  StressRK4(G, S, g, T, 4000);
  Rotate(w, T, S0m, E);
  for (int k = 0; k < 6; k++) CHECK(S[k] == Approx(E[CsphSymRow(k)][CsphSymCol(k)]).margin(1e-12)); // RK4 ~ (|w| dt)^4
  CHECK(CsphVonMises(S) == Approx(vm0).epsilon(1e-12)); // a rotation does not load
  // a stretch: each diagonal rate 2G (D_ii - tr/3), sum zero; a shear D_xz loads S_xz only
  const double gd[9] = {0.7, 0, 0, 0, -0.2, 0, 0, 0, 0.5}, zero[6] = {0, 0, 0, 0, 0, 0};
  double       dS[6];
  CsphStressRate(G, zero, gd, 0.0, dS);
  CHECK(dS[0] == Approx(2 * G * (0.7 - 1.0 / 3)).epsilon(1e-15));
  CHECK(dS[3] == Approx(2 * G * (-0.2 - 1.0 / 3)).epsilon(1e-15));
  CHECK(dS[5] == Approx(2 * G * (0.5 - 1.0 / 3)).epsilon(1e-15));
  CHECK(std::fabs(dS[0] + dS[3] + dS[5]) < 1e-15);
  CHECK((dS[1] == 0 && dS[2] == 0 && dS[4] == 0));
  const double gs[9] = {0, 0, 0.6, 0, 0, 0, 0, 0, 0};
  CsphStressRate(G, zero, gs, 0.0, dS);
  CHECK(dS[2] == Approx(2 * G * 0.3).epsilon(1e-15)); // D_xz = 0.3
  CHECK((dS[0] == 0 && dS[1] == 0 && dS[3] == 0 && dS[4] == 0 && dS[5] == 0));
  // radial return of pure shear S_yz = tau: yields at Y/sqrt(3), direction kept
  const double Y = 0.33, tau = 0.3;
  double       P[6] = {0, 0, 0, 0, tau, 0};
  const double dep  = CsphRadialReturn(G, Y, P);
  CHECK(CsphVonMises(P) == Approx(Y).epsilon(1e-14));
  CHECK(P[4] == Approx(Y / std::sqrt(3.0)).epsilon(1e-14));
  CHECK(dep == Approx((std::sqrt(3.0) * tau - Y) / (3 * G)).epsilon(1e-14));
}

TEST_CASE("3-D: a uniform gas at rest stays at rest with walls on all six faces and with periodic sides", "[uniform]")
{
  for (const char *bc : {"wall", "periodic"})
    for (const char *variant : kVariants) {
      CsphSim *sim = MakeSim(std::string(kGas) + variant + Box(bc, bc, "wall") + " -csph_body0_p 1");
      REQUIRE(sim);
      INFO("bc " << bc << variant);
      // a symmetric lattice completed by mirrors or images cancels every pair sum: round-off
      // (rates scaled by h; P/rho = 1)
      CHECK(MaxRate(sim) < 1e-12);
      CsphSimDestroy(&sim);
    }
}

TEST_CASE("3-D: a uniformly stressed solid at rest stays at rest (periodic box, every variant)", "[solid][uniform]")
{
  for (const char *variant : kVariants) {
    CsphSim *sim = MakeSim(Solid("elastic") + variant + Box("periodic", "periodic", "periodic") + " -csph_body0_e 0");
    REQUIRE(sim);
    State                  s = GetState(sim);
    const CsphStateLayout &L = sim->P.layout;
    REQUIRE(L.nstress == 6);
    const double S0[6] = {0.03, -0.02, 0.015, 0.01, 0.005, -0.04};
    for (PetscInt i = 0; i < s.n; i++)
      for (int c = 0; c < 6; c++) s.x[i * L.bs + L.stress + c] = S0[c];
    RestoreState(sim, s);
    INFO(variant);
    CHECK(MaxRate(sim) < 1e-14); // round-off of pair sums of a stress 1e-2, scaled by h
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("3-D: corrected gradients are exact for linear fields in a ball with a free surface", "[gradient]")
{
  CsphSim *sim = MakeSim(std::string(kGas) +
                         " -csph_reconstruction muscl -csph_correction kgc -csph_dx 0.05 -csph_nbodies 1"
                         " -csph_body0_shape disk -csph_body0_centre 0,0,0 -csph_body0_radius 0.3 -csph_body0_rho 2"
                         " -csph_body0_p 3");
  REQUIRE(sim);
  // rho, P, U_x, U_y, U_z = c0 + c . x
  const double c[5][4] = {
    {2, 0.5, -0.3, 0.2}, {3, -1, 2, 0.4}, {0.1, 0.7, -0.2, 0.3}, {-0.4, 0.3, 0.9, -0.1}, {0.2, -0.6, 0.1, 0.5}};
  auto  At = [&](int q, const PetscReal *x) { return c[q][0] + c[q][1] * x[0] + c[q][2] * x[1] + c[q][3] * x[2]; };
  State s  = GetState(sim);
  const CsphStateLayout &L = sim->P.layout;
  for (PetscInt i = 0; i < s.n; i++) {
    PetscReal   *x   = &s.x[i * L.bs];
    const double rho = At(0, &x[L.x]), P = At(1, &x[L.x]);
    double       ke = 0;
    for (int d = 0; d < 3; d++) {
      x[L.u + d] = At(2 + d, &x[L.x]);
      ke += 0.5 * x[L.u + d] * x[L.u + d];
    }
    x[L.eps] = -std::log(rho / sim->rhs.k.rho0[i]);
    x[L.E]   = P / (0.4 * rho) + ke;
  }
  RestoreState(sim, s);
  Rhs(sim);
  double worst        = 0;
  int    clamped_deep = 0, exact = 0;
  for (PetscInt i = 0; i < NOwn(sim); i++) {
    const CsphGrad  *g = &sim->rhs.gu[i];
    const PetscReal *x = Rec(sim, i).x;
    // the free-surface guard acts where L is far from the identity: the outer layer only
    double M[3][3], lmax = 0;
    for (int k = 0; k < 6; k++) M[CsphSymRow(k)][CsphSymCol(k)] = M[CsphSymCol(k)][CsphSymRow(k)] = g->Li[k];
    for (int d = 0; d < 3; d++) lmax = std::fmax(lmax, std::fabs(M[d][0]) + std::fabs(M[d][1]) + std::fabs(M[d][2]));
    const bool deep = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) < 0.3 - 0.075;
    double     err  = 0;
    for (int q = 0; q < 5; q++)
      for (int d = 0; d < 3; d++) {
        const double scale = std::fabs(c[q][1]) + std::fabs(c[q][2]) + std::fabs(c[q][3]);
        err                = std::fmax(err, std::fabs(g->g[q][d] - c[q][1 + d]) / scale);
      }
    if (deep) {
      worst = std::fmax(worst, err);
      exact++;
      clamped_deep += lmax >= 1.0 / sim->ph.kgc_eig_min * (1 - 1e-12);
    }
  }
  worst = GlobalMax(worst);
  INFO("worst relative error of the particles more than 1.5 dx inside: " << worst << " over " << exact);
  CHECK(exact > 0);
  CHECK(clamped_deep == 0);
  CHECK(worst < 1e-11); // exact up to round-off of the sums
  CsphSimDestroy(&sim);
}

TEST_CASE("3-D: total momentum and energy conserved to round-off per RHS, gas and solid, every variant",
          "[conservation]")
{
  for (const char *variant : kVariants)
    for (const char *strength : {"none", "gas_shear", "elastic_plastic"}) {
      const bool solid = std::string(strength) == "elastic_plastic";
      // a ball and a block with random velocities, densities, energies (and stresses) in free space;
      // gas_shear: a gas with the fluid pairs' shear contact (-csph_gas_shear)
      CsphSim *sim = MakeSim(
        (solid ? Solid(strength) : std::string(kGas)) + variant + " -csph_energy total" +
        (std::string(strength) == "gas_shear" ? " -csph_gas_shear 2" : "") +
        " -csph_dx 0.05 -csph_nbodies 2 -csph_body0_shape disk -csph_body0_centre 0,0,0"
        " -csph_body0_radius 0.3 -csph_body0_rho 1 -csph_body0_e 0.01 -csph_body1_box 0.35,0.6,-0.2,0.2,-0.2,0.2"
        " -csph_body1_rho 1.1 -csph_body1_e 0.02 -csph_body1_velocity -0.05,0.02,0.01");
      REQUIRE(sim);
      State                  s = GetState(sim);
      const CsphStateLayout &L = sim->P.layout;
      for (PetscInt i = 0; i < s.n; i++) {
        PetscReal *x  = &s.x[i * L.bs];
        const long id = Id(sim, i);
        for (int d = 0; d < 3; d++) x[L.u + d] += 0.02 * Hash(id, d);
        x[L.eps] = 0.02 * Hash(id, 3);
        for (PetscInt c = 0; c < L.nstress; c++) x[L.stress + c] = 0.03 * Hash(id, 4 + (int)c);
        double ke = 0;
        for (int d = 0; d < 3; d++) ke += 0.5 * x[L.u + d] * x[L.u + d];
        x[L.E] = 0.02 + ke; /* total energy form (chosen below): e = 0.02 */
      }
      RestoreState(sim, s);
      double rel[4];
      Imbalance(sim, rel);
      INFO(strength << variant << ": x " << rel[0] << ", y " << rel[1] << ", z " << rel[2] << ", energy " << rel[3]);
      // round-off of a sum of ~10^5 pair terms of either sign, relative to sum |terms|
      for (int k = 0; k < 4; k++) CHECK(rel[k] < 1e-13);
      CsphSimDestroy(&sim);
    }
}

TEST_CASE("3-D: the stretch factor of -csph_h_stretch", "[units][stretch]")
{
  // sigma_max / det(F)^(1/3): 4^(2/3) for F = diag(4, 1, 1), the golden ratio for a simple shear, 1 for a rotation
  const PetscReal D1[9] = {3, 0, 0, 0, 0, 0, 0, 0, 0}, D2[9] = {0, 1, 0, 0, 0, 0, 0, 0, 0};
  const PetscReal c = std::cos(0.7), s = std::sin(0.7), D3[9] = {c - 1, -s, 0, s, c - 1, 0, 0, 0, 0};
  CHECK(CsphStretchFactor(D1) == Approx(std::pow(4.0, 2.0 / 3.0)).epsilon(1e-13));
  CHECK(CsphStretchFactor(D2) == Approx(0.5 * (1 + std::sqrt(5.0))).epsilon(1e-13));
  CHECK(CsphStretchFactor(D3) == Approx(1.0).epsilon(1e-13));
}
