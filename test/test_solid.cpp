// Solids (issue 12): the stress-carrying contact (docs/method-notes.md 11) keeps equilibrium
// states at rest and conserves what the scheme conserves with strength on.
#include <catch2/catch.hpp>
#include "helpers.hpp"
#include <cmath>

// a Mie-Grueneisen solid in nondimensional units (rho0 = c0 = 1), elastic or elastic-plastic
static std::string Solid(const char *strength)
{
  return SolidOptions(strength);
}

static const char *kSolidVariants[] = {
  " -csph_reconstruction none -csph_correction none", " -csph_reconstruction muscl -csph_correction none",
  " -csph_reconstruction none -csph_correction kgc", " -csph_reconstruction muscl -csph_correction kgc"};

// sets the deviatoric stress of every particle: S(id) (a function of the particle)
template <class F> static void SetStress(CsphSim *sim, F S)
{
  State                  s = GetState(sim);
  const CsphStateLayout &L = sim->P.layout;
  for (PetscInt i = 0; i < s.n; i++) S(Id(sim, i), &s.x[i * L.bs], &s.x[i * L.bs + L.stress]);
  RestoreState(sim, s);
}

static double MaxRate(CsphSim *sim)
{
  return MaxRateTimesH(sim);
}

TEST_CASE("solids: the state carries stress and plastic strain only when a material has strength", "[solid][units]")
{
  CsphSim *sim = MakeSim(Solid("elastic_plastic") + " -csph_geometry planar -csph_dx 0.1 -csph_nbodies 1"
                                                    " -csph_body0_box 0,1,0,1 -csph_body0_rho 1 -csph_body0_e 0");
  REQUIRE(sim);
  const CsphStateLayout &L = sim->P.layout;
  CHECK(L.nstress == CSPH_NSYM);
  CHECK(L.stress >= 0);
  CHECK(L.plastic >= 0);
  CsphSimDestroy(&sim);
  sim = MakeSim(Solid("elastic") + " -csph_geometry planar -csph_dx 0.1 -csph_nbodies 1"
                                   " -csph_body0_box 0,1,0,1 -csph_body0_rho 1 -csph_body0_e 0");
  REQUIRE(sim);
  CHECK(sim->P.layout.nstress == CSPH_NSYM);
  CHECK(sim->P.layout.plastic < 0);
  CsphSimDestroy(&sim);
}

// a 0.4 x 0.2 body filling its domain, periodic along y, with the x sides given (r-z: the axis at r = 0)
static std::string FilledBox(const char *geom, const char *xsides, const char *rho)
{
  return std::string(" -csph_geometry ") + geom + " -csph_dx 0.02 -csph_domain 0,0.4,0,0.2" + xsides +
         " -csph_bc_ylo periodic -csph_bc_yhi periodic -csph_nbodies 1 -csph_body0_box 0,0.4,0,0.2 -csph_body0_rho " +
         rho + " -csph_body0_e 0.01";
}

TEST_CASE("a uniformly stressed solid at rest stays at rest (periodic box, every variant)", "[solid][uniform]")
{
  for (const char *variant : kSolidVariants) {
    CsphSim *sim = MakeSim(Solid("elastic") + variant +
                           FilledBox("planar", " -csph_bc_xlo periodic -csph_bc_xhi periodic", "1.05"));
    REQUIRE(sim);
    SetStress(sim, [](long, PetscReal *, PetscReal *S) {
      S[0] = 0.03;
      S[1] = -0.02;
      S[2] = 0.01;
    });
    INFO(variant);
    // a symmetric lattice cancels every pair sum: round-off (rates scaled by h, of a stress 1e-2)
    CHECK(MaxRate(sim) < 1e-14);
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("a stress-free solid with free surfaces stays at rest (planar and axisymmetric)", "[solid][uniform]")
{
  for (const char *geom : {"planar", "axisymmetric"})
    for (const char *variant : kSolidVariants) {
      CsphSim *sim = MakeSim(Solid("elastic_plastic") + variant + " -csph_geometry " + geom +
                             " -csph_dx 0.05 -csph_nbodies 1 -csph_body0_shape disk -csph_body0_centre 1,0"
                             " -csph_body0_radius 0.4 -csph_body0_rho 1 -csph_body0_e 0");
      REQUIRE(sim);
      INFO(geom << variant);
      // P = 0 at rho0, e = 0 and S = 0: no traction anywhere, exactly
      CHECK(MaxRate(sim) == 0.0);
      CsphSimDestroy(&sim);
    }
}

// a solid disk and a block with random velocities, densities, energies and stresses, away from the axis
static CsphSim *StressedBlob(const std::string &opts)
{
  CsphSim *sim = MakeSim(Solid("elastic_plastic") + opts +
                         " -csph_dx 0.03 -csph_nbodies 2 -csph_body0_shape disk -csph_body0_centre 1.5,0"
                         " -csph_body0_radius 0.3 -csph_body0_rho 1 -csph_body0_e 0.01 -csph_body1_box 1.9,2.2,-0.2,0.2"
                         " -csph_body1_rho 1.1 -csph_body1_e 0.02 -csph_body1_velocity -0.05,0.02");
  if (!sim) return sim;
  const CsphStateLayout &L = sim->P.layout;
  SetStress(sim, [&L](long id, PetscReal *x, PetscReal *S) {
    x[L.u] += 0.02 * Hash(id, 0);
    x[L.u + 1] += 0.02 * Hash(id, 1);
    x[L.eps] = 0.02 * Hash(id, 2);
    for (int c = 0; c < CSPH_NSYM; c++) S[c] = 0.03 * Hash(id, 4 + c);
  });
  return sim;
}

TEST_CASE("solids: total momentum and energy conserved to round-off per RHS in all four variants",
          "[solid][conservation]")
{
  double rel[3];
  for (const char *variant : kSolidVariants) {
    for (const char *scheme : {"harmonic", "arithmetic", "geometric"})
      for (const char *energy : {"total", "internal"}) {
        CsphSim *sim = StressedBlob(std::string(variant) + " -csph_geometry axisymmetric -csph_scheme " + scheme +
                                    " -csph_energy " + energy);
        REQUIRE(sim);
        Imbalance(sim, rel);
        INFO(scheme << variant << " " << energy << ": z-momentum " << rel[1] << ", energy " << rel[2]);
        // round-off of a sum of ~10^4 pair terms of either sign, relative to sum |terms|
        // (the internal form: sum m (de + U.dU) is the balance)
        if (std::string(energy) == "total") {
          CHECK(rel[1] < 1e-13);
          CHECK(rel[2] < 1e-13);
        } else {
          auto                   f    = Rhs(sim);
          const CsphStateLayout &L    = sim->P.layout;
          State                  st   = GetState(sim);
          double                 s[2] = {0, 0};
          for (PetscInt i = 0; i < NOwn(sim); i++) {
            double dE = f[i * L.bs + L.E];
            for (int d = 0; d < 2; d++) dE += st.x[i * L.bs + L.u + d] * f[i * L.bs + L.u + d];
            s[0] += Mass(sim, i) * dE;
            s[1] += std::fabs(Mass(sim, i) * dE);
          }
          RestoreState(sim, st);
          MPI_Allreduce(MPI_IN_PLACE, s, 2, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
          CHECK(rel[1] < 1e-13);
          CHECK(std::fabs(s[0]) / s[1] < 1e-13);
        }
        CsphSimDestroy(&sim);
      }
    CsphSim *sim = StressedBlob(std::string(variant) + " -csph_geometry planar");
    REQUIRE(sim);
    Imbalance(sim, rel);
    INFO("planar" << variant << ": x " << rel[0] << ", y " << rel[1] << ", energy " << rel[2]);
    CHECK(rel[0] < 1e-13);
    CHECK(rel[1] < 1e-13);
    CHECK(rel[2] < 1e-13);
    CsphSimDestroy(&sim);
  }
}

// u_y = A sin(kx), S_xy = B cos(kx) in a periodic box, P uniform: the continuum rates are
// dU_y/dt = -B k sin(kx)/rho, de/dt = S:D/rho = B cos(kx) A k cos(kx)/rho, dS_xy/dt = G A k cos(kx)
// (the rotation terms are of second order in the amplitudes, far below the bounds). Returns the
// largest relative error of each over the particles.
static void ShearModeErrors(const char *variant, double dx, double err[3])
{
  const double A = 1e-3, B = 1e-3, k = 2 * M_PI, G = 0.5;
  CsphSim     *sim = MakeSim(Solid("elastic") + variant + " -csph_geometry planar -csph_dx " + std::to_string(dx) +
                             " -csph_domain 0,1,0,0.1 -csph_bc_xlo periodic"
                                 " -csph_bc_xhi periodic -csph_bc_ylo periodic -csph_bc_yhi periodic -csph_nbodies 1"
                                 " -csph_body0_box 0,1,0,0.1 -csph_body0_rho 1 -csph_body0_e 0");
  REQUIRE(sim);
  const CsphStateLayout &L = sim->P.layout;
  SetStress(sim, [&](long, PetscReal *x, PetscReal *S) {
    x[L.u + 1] = A * std::sin(k * x[L.x]);
    x[L.E] += 0.5 * x[L.u + 1] * x[L.u + 1];
    S[1] = B * std::cos(k * x[L.x]);
  });
  auto  f  = Rhs(sim);
  State st = GetState(sim);
  err[0] = err[1] = err[2] = 0;
  for (PetscInt i = 0; i < NOwn(sim); i++) {
    const PetscReal *x = &st.x[i * L.bs], *r = &f[i * L.bs];
    const double     sn = std::sin(k * x[L.x]), cs = std::cos(k * x[L.x]);
    const double     de = r[L.E] - x[L.u + 1] * r[L.u + 1]; // total form: de = dE - U.dU
    err[0]              = std::fmax(err[0], std::fabs(r[L.u + 1] + B * k * sn) / (B * k));
    err[1]              = std::fmax(err[1], std::fabs(de - A * B * k * cs * cs) / (A * B * k));
    err[2]              = std::fmax(err[2], std::fabs(r[L.stress + 1] - G * A * k * cs) / (G * A * k));
  }
  RestoreState(sim, st);
  MPI_Allreduce(MPI_IN_PLACE, err, 3, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  PetscPrintf(PETSC_COMM_WORLD, "shear mode, dx %g%s: relative errors dU_y %.2e, de %.2e, dS_xy %.2e\n", dx, variant,
              err[0], err[1], err[2]);
  CsphSimDestroy(&sim);
}

TEST_CASE("solids: a shear mode's rates are the continuum's (stress power into e, traction into U, Hooke into S)",
          "[solid][rates]")
{
  // bounds: 1.25 times the largest of the three errors measured at 100 particles per wavelength, at
  // the default eta = 1.35 (first order 5.6e-2, MUSCL 2.0e-2, correction 5.5e-2, MUSCL + correction
  // 7.7e-3; at the former eta = 1.2: 5.5e-2, 1.4e-2, 4.8e-2, 8.1e-3). Without the
  // reconstruction the Riemann part (tau_r - tau_l)/(2 Z_s) of the contact velocity is O(k dx) of
  // the velocity term; the limiter clips at the mode's extrema, so the largest error is first order
  const double bound[4] = {0.07, 0.025, 0.06, 0.01};
  double       err[3], fine[3];
  for (int v = 0; v < 4; v++) {
    ShearModeErrors(kSolidVariants[v], 0.01, err);
    INFO(kSolidVariants[v]);
    for (int q = 0; q < 3; q++) CHECK(err[q] < bound[v]);
  }
  // the default (MUSCL + correction) converges: measured 8.1e-3, 5.0e-3, 8.1e-3 -> 4.1e-3, 2.2e-3, 4.1e-3
  ShearModeErrors(kSolidVariants[3], 0.01, err);
  ShearModeErrors(kSolidVariants[3], 0.005, fine);
  for (int q = 0; q < 3; q++) CHECK(fine[q] < 0.6 * err[q]);
}

TEST_CASE("solids: a hoop-stressed tube in equilibrium (S_rr = S_tt) has no radial acceleration", "[solid][axis]")
{
  // sigma_rr = sigma_tt, sigma_rz = 0, uniform: (sigma_rr - sigma_tt)/r = 0, the r-z divergence is
  // zero, so the tube is at rest; the hoop term must carry P - S_tt (docs/method-notes.md 11)
  for (const char *scheme : {"harmonic", "parshikov2000"}) {
    CsphSim *sim = MakeSim(Solid("elastic") + " -csph_correction kgc -csph_reconstruction muscl -csph_scheme " +
                           scheme +
                           " -csph_geometry axisymmetric -csph_dx 0.01 -csph_domain 0,0.3,0,0.1 -csph_bc_xhi wall"
                           " -csph_bc_ylo periodic -csph_bc_yhi periodic -csph_nbodies 1 -csph_body0_box 0,0.3,0,0.1"
                           " -csph_body0_rho 1.02 -csph_body0_e 0");
    REQUIRE(sim);
    SetStress(sim, [](long, PetscReal *, PetscReal *S) {
      S[0] = 0.01; // S_rr = S_tt = 0.01, S_zz = -0.02
      S[1] = 0.0;
      S[2] = -0.02;
    });
    auto                   f     = Rhs(sim);
    const CsphStateLayout &L     = sim->P.layout;
    double                 worst = 0;
    for (PetscInt i = 0; i < NOwn(sim); i++)
      worst = std::fmax(worst, std::fabs(f[i * L.bs + L.u]) * Rec(sim, i).r / 0.03); // |dU_r/dt| r rho / |sigma|
    MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    INFO(scheme << ": max |dU_r/dt| r rho/|sigma| " << worst);
    // as the uniform gas state of test_scheme.cpp: the harmonic factor with the correction balances
    // the hoop term to round-off, and the axis zone's f = 1 sums a uniform lattice exactly
    CHECK(worst < 1e-11);
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("rigid walls: a solid sliding along a free-slip wall keeps its motion, a no-slip wall brakes it",
          "[solid][wall]")
{
  for (const char *bc : {"wall", "noslip"})
    for (const char *variant : kSolidVariants) {
      CsphSim *sim = MakeSim(Solid("elastic") + variant + " -csph_geometry planar -csph_dx 0.02" +
                             " -csph_domain 0,0.2,0,0.2 -csph_bc_xlo " + bc +
                             " -csph_bc_ylo periodic -csph_bc_yhi periodic -csph_nbodies 1"
                             " -csph_body0_box 0,0.2,0,0.2 -csph_body0_rho 1 -csph_body0_e 0"
                             " -csph_body0_velocity 0,0.01");
      REQUIRE(sim);
      auto                   f     = Rhs(sim);
      const CsphStateLayout &L     = sim->P.layout;
      double                 other = 0, wall = 0; // largest |rate| away from the wall row; mean dU_y/dt at it
      int                    nw = 0;
      for (PetscInt i = 0; i < NOwn(sim); i++) {
        const bool at = Rec(sim, i).x[0] < 0.02;
        if (at) {
          wall += f[i * L.bs + L.u + 1];
          nw++;
        }
        for (PetscInt c = L.u; c < L.bs; c++)
          if (!at || c != L.u + 1) other = std::fmax(other, std::fabs(f[i * L.bs + c]) * Rec(sim, i).h);
      }
      MPI_Allreduce(MPI_IN_PLACE, &other, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
      MPI_Allreduce(MPI_IN_PLACE, &wall, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
      MPI_Allreduce(MPI_IN_PLACE, &nw, 1, MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
      wall /= nw;
      PetscPrintf(PETSC_COMM_WORLD, "%s%s: mean dU_y/dt at the wall %.3e, largest other rate * h %.3e\n", bc, variant,
                  wall, other);
      if (std::string(bc) == "wall") {
        // uniform motion along a free-slip wall: the mirror's shear contact has zero traction
        CHECK(std::fabs(wall) < 1e-14);
        CHECK(other < 1e-14);
      } else {
        // the no-slip ghost moves at -U: the wall row is braked by the shear contact, of the order
        // of Z_s U / (rho dx) = 0.707 * 0.01 / 0.02 = 0.35 (measured -0.25 with MUSCL, -0.38 without)
        CHECK(wall < -0.05);
      }
      CsphSimDestroy(&sim);
    }
}

TEST_CASE("Johnson-Cook yield: hardening, rate and thermal softening at known states", "[solid][units]")
{
  CsphSim *sim = MakeSim(" -csph_materials steel -csph_material_steel_eos miegruneisen"
                         " -csph_material_steel_strength johnson_cook -csph_progress 0 -csph_geometry planar"
                         " -csph_dx 0.1 -csph_nbodies 1 -csph_body0_box 0,1,0,1 -csph_body0_rho 7810 -csph_body0_e 0");
  REQUIRE(sim);
  const CsphStrength *s = &sim->ph.mats.strength[0];
  REQUIRE(s->ops.moduli);
  PetscReal         G, Y;
  CsphStrengthState q = {7810, 0, 0, 0};
  s->ops.moduli(s, &q, &G, &Y); // 4340 defaults: Y = A at eps_p = 0, room temperature, rate <= rate0
  CHECK(G == Approx(77.5e9));
  CHECK(Y == Approx(792e6));
  q.epsp = 0.5;
  q.rate = 1e4;
  q.e    = 477.0 * 747.5; // T = 298 + 747.5 K: T* = 0.5
  s->ops.moduli(s, &q, &G, &Y);
  const double expect = (792e6 + 510e6 * std::pow(0.5, 0.26)) * (1 + 0.014 * std::log(1e4)) * (1 - std::pow(0.5, 1.03));
  CHECK(Y == Approx(expect).epsilon(1e-12));
  CHECK(s->ops.temperature(s, &q) == Approx(1045.5));
  q.e = 477.0 * 2000; // above the melting point: no strength
  s->ops.moduli(s, &q, &G, &Y);
  CHECK(Y == 0.0);
  CsphSimDestroy(&sim);
}

TEST_CASE("two materials do not pull on each other: a tensile state separates at their interface", "[solid][interface]")
{
  // a periodic strip in uniform tension (rho < rho0: P < 0), made of two bodies of one material
  // or of two materials with the same parameters: one material carries the tension (at rest),
  // two release it at their interfaces (x = 0.2 and the periodic seam), whose rows accelerate apart
  for (const char *mats : {"a", "a,b"}) {
    std::string m = std::string(" -csph_progress 0 -csph_materials ") + mats;
    for (const char *n : {"a", "b"})
      m += std::string(" -csph_material_") + n + "_eos miegruneisen -csph_material_" + n + "_rho0 1 -csph_material_" +
           n + "_c0 1 -csph_material_" + n + "_s 1.5 -csph_material_" + n + "_Gamma0 2 -csph_material_" + n +
           "_strength elastic -csph_material_" + n + "_shear_modulus 0.5";
    CsphSim *sim = MakeSim(m +
                           " -csph_geometry planar -csph_dx 0.02 -csph_domain 0,0.4,0,0.1 -csph_bc_xlo periodic"
                           " -csph_bc_xhi periodic -csph_bc_ylo periodic -csph_bc_yhi periodic -csph_nbodies 2"
                           " -csph_body0_box 0,0.2,0,0.1 -csph_body0_rho 0.995 -csph_body0_e 0"
                           " -csph_body1_box 0.2,0.4,0,0.1 -csph_body1_rho 0.995 -csph_body1_e 0"
                           " -csph_body1_material " +
                           std::string(std::string(mats) == "a" ? "a" : "b"));
    REQUIRE(sim);
    auto                   f     = Rhs(sim);
    const CsphStateLayout &L     = sim->P.layout;
    double                 apart = 1e300, other = 0; // the interface rows' dU_x away from each other; the rest
    for (PetscInt i = 0; i < NOwn(sim); i++) {
      const double x = Rec(sim, i).x[0], du = f[i * L.bs + L.u];
      if (std::fabs(x - 0.19) < 1e-9 || std::fabs(x - 0.39) < 1e-9) apart = std::fmin(apart, -du); // left faces
      else if (std::fabs(x - 0.21) < 1e-9 || std::fabs(x - 0.01) < 1e-9) apart = std::fmin(apart, du);
      else other = std::fmax(other, std::fabs(du));
    }
    MPI_Allreduce(MPI_IN_PLACE, &apart, 1, MPI_DOUBLE, MPI_MIN, PETSC_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &other, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    PetscPrintf(PETSC_COMM_WORLD,
                "tensile strip, materials %s: interface rows apart at >= %.3e, others |dU_x| <= %.3e\n", mats, apart,
                other);
    if (std::string(mats) == "a") CHECK(std::fabs(apart) < 1e-12); // uniform: at rest to round-off
    else CHECK(apart > 0.01); // tension |P| ~ 5e-3 released over a row: ~ |P| / (rho dx) ~ 0.25
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("solids next to the axis: the zone conserves z-momentum and energy per RHS (exchange)", "[solid][axis]")
{
  for (const char *variant : kSolidVariants) {
    CsphSim *sim = MakeSim(Solid("elastic_plastic") + variant + FilledBox("axisymmetric", "", "1"));
    REQUIRE(sim);
    const CsphStateLayout &L = sim->P.layout;
    SetStress(sim, [&L](long id, PetscReal *x, PetscReal *S) {
      x[L.u] += 0.02 * Hash(id, 0);
      x[L.u + 1] += 0.02 * Hash(id, 1) + 0.01; // a net z-momentum
      x[L.eps] = 0.02 * Hash(id, 2);
      for (int c = 0; c < CSPH_NSYM; c++) S[c] = 0.03 * Hash(id, 4 + c);
    });
    double rel[3];
    Imbalance(sim, rel);
    INFO(variant << ": z-momentum " << rel[1] << ", energy " << rel[2]);
    CHECK(rel[1] < 1e-13);
    CHECK(rel[2] < 1e-13);
    CsphSimDestroy(&sim);
  }
}
