// Scheme properties: uniform states stay uniform; total momentum and energy are conserved to
// round-off by the conservative family (docs/method.md eqs. 12-14, conditions 1 and 2).
#include <catch2/catch.hpp>
#include "helpers.hpp"
#include <cmath>
#include <cstdio>

static double GlobalMax(double v)
{
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return v;
}
static void GlobalSum(double *v, int n)
{
  MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
}

// Lattice sum X = sum_b dx^2 d |W'(d/h)| / h^2 cos^2(theta) over a square lattice (the SPH
// gradient of x at a lattice point, 1 in the continuum). Its defect 1 - X is the hoop
// imbalance of a uniform state in the conservative schemes: (1 - X) P / (rho r).
static double LatticeSum(const char *kernel, double eta)
{
  CsphKernel k;
  CsphKernelFromName(PETSC_COMM_WORLD, kernel, &k);
  double s = 0;
  for (int i = -8; i <= 8; i++)
    for (int j = -8; j <= 8; j++) {
      double d = std::hypot(i, j);
      if (d == 0) continue;
      s += d * (-CsphKerneldW(&k, d / eta, eta)) / eta * (i / d) * (i / d);
    }
  return s;
}

// Largest |rate| of U, eps and E over all particles, times h / scale (a velocity): round-off
// when a state is exactly in equilibrium.
static double MaxScaledRate(CsphSim *sim, double scale)
{
  auto        f = Rhs(sim);
  const Slots S(sim);
  double      big = 0;
  for (PetscInt i = 0; i < NOwn(sim); i++)
    for (int c = S.ux; c < S.bs; c++) big = std::fmax(big, std::fabs(f[i * S.bs + c]) * Rec(sim, i).h / scale);
  return GlobalMax(big);
}

static const char *kGas        = " -csph_materials gas -csph_material_gas_gamma 1.4 -csph_progress 0";
static const char *kFirstOrder = " -csph_reconstruction none -csph_correction none";

TEST_CASE("a uniform state at rest stays at rest in planar geometry with walls and periodic sides", "[uniform]")
{
  for (const char *bc : {"wall", "periodic"}) {
    std::string opts = std::string(kGas) + kFirstOrder +
                       " -csph_geometry planar -csph_dx 0.01 -csph_domain 0,0.4,0,0.2 -csph_bc_xlo " + bc +
                       " -csph_bc_xhi " + bc +
                       " -csph_bc_ylo wall -csph_bc_yhi wall -csph_nbodies 1 -csph_body0_box 0,0.4,0,0.2 "
                       "-csph_body0_rho 1 -csph_body0_p 1";
    CsphSim *sim = MakeSim(opts);
    REQUIRE(sim);
    // rates scaled by h (P/rho = 1): a symmetric lattice cancels exactly, up to round-off
    INFO("bc " << bc);
    CHECK(MaxScaledRate(sim, 1.0) < 1e-12);
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("a uniform state at rest next to the axis: exact in the axis zone, bounded by the lattice defect elsewhere",
          "[uniform][axis]")
{
  for (const char *variant :
       {" -csph_reconstruction none -csph_correction none", " -csph_reconstruction none -csph_correction kgc",
        " -csph_correction kgc -csph_reconstruction muscl"})
    for (const char *scheme : {"harmonic", "arithmetic", "geometric", "parshikov2000"}) {
      // the bounds below were measured at eta = 1.2, where the arithmetic and geometric factors' O(h/r)
      // part is smaller (at 1.35 the arithmetic one without correction reaches 1.95 times the defect); the
      // harmonic scheme, the default, is checked at the default eta
      const std::string eta = std::string(scheme) == "harmonic" ? "" : " -csph_eta 1.2";
      std::string       opts =
        std::string(kGas) + variant + eta + " -csph_geometry axisymmetric -csph_scheme " + scheme +
        " -csph_dx 0.01 -csph_domain 0,0.3,0,0.1 -csph_bc_xhi wall -csph_bc_ylo periodic -csph_bc_yhi periodic"
        " -csph_nbodies 1 -csph_body0_box 0,0.3,0,0.1 -csph_body0_rho 1 -csph_body0_p 1";
      CsphSim *sim = MakeSim(opts);
      REQUIRE(sim);
      auto         f = Rhs(sim);
      const Slots  S(sim);
      const double defect = std::fabs(1.0 - LatticeSum("cubic", sim->ph.eta));
      double       zero = 0, zone = 0, hoop = 0;
      for (PetscInt i = 0; i < NOwn(sim); i++) {
        const CsphPart *p = &Rec(sim, i);
        for (int c : {S.uy, S.eps, S.E}) zero = std::fmax(zero, std::fabs(f[i * S.bs + c]) * p->h);
        const double ar = std::fabs(f[i * S.bs + S.ux]);
        if (p->beta == 1.0 || !sim->ph.scheme.conservative) zone = std::fmax(zone, ar * p->h);
        else hoop = std::fmax(hoop, ar * p->r);
      }
      INFO(scheme << variant << ": lattice defect " << defect << ", max |dUr/dt| r rho/P " << GlobalMax(hoop));
      PetscPrintf(PETSC_COMM_WORLD, "uniform state, %s%s: max |dUr/dt| r rho/P = %.3e (lattice defect %.3e)\n", scheme,
                  variant, GlobalMax(hoop), defect);
      CHECK(GlobalMax(zero) < 1e-12);
      // parshikov2000 (and every scheme inside the axis zone) uses the cross-sections S_b as
      // they stand: a uniform lattice cancels exactly
      CHECK(GlobalMax(zone) < 1e-12);
      // conservative schemes: the hoop term P/(rho r) is balanced by the lattice sum X, so the
      // residual is (1 - X) P/(rho r) (the mean radius factor of each scheme changes it by
      // O(h/r)); allow 1.5 times the lattice defect
      const bool kgc = std::string(variant).find("kgc") != std::string::npos;
      if (kgc && std::string(scheme) == "harmonic") {
        // eqs. 15-17 (the harmonic member with L^-1): the harmonic factor is linear in r_b and
        // the corrected gradient of r is exact, so the hoop term is balanced to round-off
        CHECK(GlobalMax(hoop) < 1e-11);
      } else if (kgc) {
        // arithmetic / geometric factors are not linear in r_b: the correction does not cancel
        // their residual (measured 1.56 and 0.80 times the lattice defect); allow 2 times
        CHECK(GlobalMax(hoop) <= 2.0 * defect);
      } else {
        CHECK(GlobalMax(hoop) <= 1.5 * defect);
      }
      CsphSimDestroy(&sim);
    }
}

// A blob with random velocities and pressures, away from the axis, free surfaces only.
static std::string Blob(const char *geom, const char *scheme)
{
  return std::string(kGas) + " -csph_geometry " + geom + " -csph_scheme " + scheme +
         " -csph_dx 0.03 -csph_nbodies 2 -csph_body0_shape disk -csph_body0_centre 1.5,0 -csph_body0_radius 0.3"
         " -csph_body0_rho 1 -csph_body0_p 1 -csph_body1_box 1.9,2.2,-0.2,0.2 -csph_body1_rho 0.2 -csph_body1_p 0.5 "
         "-csph_body1_velocity -0.5,0.2";
}

static void Perturb(CsphSim *sim)
{
  State       s = GetState(sim);
  const Slots S(sim);
  for (PetscInt i = 0; i < s.n; i++) {
    PetscReal *x  = &s.x[i * S.bs];
    long       id = Id(sim, i);
    x[S.ux] += 0.2 * Hash(id, 0);
    x[S.uy] += 0.2 * Hash(id, 1);
    x[S.eps] = 0.1 * Hash(id, 2);
    /* the energy slot holds E (total and dual forms) or e (-csph_energy internal); dual: e beside */
    const double k = 0.5 * (x[S.ux] * x[S.ux] + x[S.uy] * x[S.uy]), e = x[S.E] + 0.5 * Hash(id, 3);
    x[S.E] = e + (sim->ph.energy == CSPH_ENERGY_INTERNAL ? 0.0 : k);
    if (S.eint >= 0) x[S.eint] = e;
  }
  RestoreState(sim, s);
}

// the RHS of a perturbed scene, and in x the state it was evaluated at
static std::vector<PetscReal> PerturbedRhs(CsphSim *sim, std::vector<double> &x)
{
  Perturb(sim);
  State st = GetState(sim);
  x.assign(st.x, st.x + st.n * Slots(sim).bs);
  RestoreState(sim, st);
  return Rhs(sim);
}

// a perturbed scene run to its end, which must not fail
static CsphSim *RunPerturbed(const std::string &opts)
{
  CsphSim *sim = MakeSim(opts);
  REQUIRE(sim);
  Perturb(sim);
  PetscBool failed = PETSC_TRUE;
  REQUIRE(CsphSimRun(sim, &failed) == 0);
  REQUIRE(!failed);
  return sim;
}

static const char *kVariants[] = {
  " -csph_reconstruction none -csph_correction none", " -csph_reconstruction muscl -csph_correction none",
  " -csph_reconstruction none -csph_correction kgc", " -csph_reconstruction muscl -csph_correction kgc"};

TEST_CASE("conservative schemes conserve total momentum and energy to round-off per RHS", "[conservation]")
{
  double rel[3];
  for (const char *variant : kVariants)
    for (const char *scheme : {"harmonic", "arithmetic", "geometric"}) {
      CsphSim *sim = MakeSim(Blob("axisymmetric", scheme) + variant);
      REQUIRE(sim);
      Perturb(sim);
      Imbalance(sim, rel);
      INFO(scheme << variant << ": z-momentum " << rel[1] << ", energy " << rel[2]);
      // round-off of a sum of ~10^4 pair terms of either sign, relative to sum |terms|
      CHECK(rel[1] < 1e-13);
      CHECK(rel[2] < 1e-13);
      CsphSimDestroy(&sim);
    }
  for (const char *variant : kVariants)
    for (const char *cap :
         {"", " -csph_h_max 0.036", " -csph_h_max 0.036 -csph_h_max_weight held"}) { /* h = 1.2 dx e^(eps/2), eps within
                                                                                        0.1: the cap holds about half */
      CsphSim *sim = MakeSim(Blob("planar", "harmonic") + variant + cap);
      REQUIRE(sim);
      Perturb(sim);
      Imbalance(sim, rel);
      INFO("planar" << variant << cap);
      CHECK(rel[0] < 1e-13);
      CHECK(rel[1] < 1e-13);
      CHECK(rel[2] < 1e-13);
      CsphSimDestroy(&sim);
    }
  for (const char *variant : kVariants) { /* at the cap (docs/method-notes.md 17): the pair weights V_q,a V_q,b */
    CsphSim *sim = MakeSim(Blob("axisymmetric", "harmonic") + variant + " -csph_h_max 0.036 -csph_h_max_weight held");
    REQUIRE(sim);
    Perturb(sim);
    Imbalance(sim, rel);
    INFO("axisymmetric, capped" << variant << ": z-momentum " << rel[1] << ", energy " << rel[2]);
    CHECK(rel[1] < 1e-13);
    CHECK(rel[2] < 1e-13);
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("a fluid pair's shear contact (-csph_gas_shear) is conservative and dissipates shear",
          "[conservation][shear]")
{
  // docs/method-notes.md 7d: the tangential contact problem of a solid without its tractions, with
  // shear impedances a fraction of the acoustic ones. It adds a pair force along the tangent and its
  // work: momentum and energy stay exact, and the kinetic energy it takes becomes heat.
  for (const char *variant : kVariants)
    for (const char *geom : {"planar", "axisymmetric"}) {
      double   rel[3], ke[2];
      CsphSim *sims[2];
      for (int s = 0; s < 2; s++) {
        sims[s] = MakeSim(Blob(geom, "harmonic") + variant + (s ? " -csph_gas_shear 2" : " -csph_gas_shear 0"));
        REQUIRE(sims[s]);
        std::vector<double> x;
        const auto          f = PerturbedRhs(sims[s], x);
        const Slots         S(sims[s]);
        ke[s] = 0;
        for (PetscInt i = 0; i < (PetscInt)(x.size() / S.bs); i++)
          ke[s] += Mass(sims[s], i) *
                   (x[i * S.bs + S.ux] * f[i * S.bs + S.ux] + x[i * S.bs + S.uy] * f[i * S.bs + S.uy]);
      }
      Imbalance(sims[1], rel);
      INFO(geom << variant << ": z-momentum " << rel[1] << ", energy " << rel[2] << ", kinetic-energy rate " << ke[0]
                << " -> " << ke[1]);
      CHECK(rel[1] < 1e-13); // round-off of ~10^4 pair terms, as for the other conservative terms
      CHECK(rel[2] < 1e-13);
      if (!std::string(geom).compare("planar")) CHECK(rel[0] < 1e-13);
      // the random velocities of Perturb shear every pair: in planar geometry each pair's shear contact
      // takes kinetic energy at a rate proportional to Z_l Z_r/(Z_l + Z_r) |v_r - v_l|^2 >= 0 (measured:
      // the rate 3.3 times the free-slip one); the bound only asks for more than round-off
      if (!std::string(geom).compare("planar")) CHECK(ke[1] < ke[0] - 1e-3 * std::fabs(ke[0]));
      for (CsphSim *&sim : sims) CsphSimDestroy(&sim);
    }
}

TEST_CASE("the volume relaxation (-csph_volume_relax) changes only the strain", "[conservation][relax]")
{
  // docs/method-notes.md 7e: it adds -ln(s_a/s_L) c_a/(tau h_a) to d eps_a/dt and nothing else, so momentum and
  // energy stay exact, and on the perturbed blob (eps random within 0.1) the strain rates do change
  for (const char *variant : kVariants) {
    double              rel[3], dmax = 0;
    std::vector<double> x0, x1;
    CsphSim            *s0 = MakeSim(Blob("axisymmetric", "harmonic") + variant + " -csph_volume_relax 0");
    CsphSim            *s1 = MakeSim(Blob("axisymmetric", "harmonic") + variant + " -csph_volume_relax 8");
    REQUIRE(s0);
    REQUIRE(s1);
    const auto  f0 = PerturbedRhs(s0, x0), f1 = PerturbedRhs(s1, x1);
    const Slots S(s1);
    for (size_t i = 0; i < f0.size(); i++)
      if ((PetscInt)(i % S.bs) == S.eps) dmax = std::max(dmax, std::fabs(f1[i] - f0[i]));
      else CHECK(f1[i] == f0[i]);
    Imbalance(s1, rel);
    INFO(variant << ": z-momentum " << rel[1] << ", energy " << rel[2] << ", largest change of a strain rate " << dmax);
    CHECK(rel[1] < 1e-13); // as for the other conservative terms
    CHECK(rel[2] < 1e-13);
    CHECK(dmax > 1e-3); // ln(s) of volumes perturbed by e^(0.1 hash): O(0.1) c/(8 h), not round-off
    CsphSimDestroy(&s0);
    CsphSimDestroy(&s1);
  }
}

TEST_CASE("the volume relaxation leaves a lattice that tiles alone, and a solid alone", "[relax]")
{
  // docs/method-notes.md 7e: it relaxes toward the square lattice's own kernel sum s_L, so a gas at rest on
  // that lattice keeps zero strain rates; toward 1 they would be ln(s_L)/8 c/h = 3e-5 (eta 1.2) and 1.2e-4
  // (eta 1.35) in units of c/h. A solid's strain is not relaxed: with a perturbed solid blob the rates are
  // those without the option, bit for bit.
  for (const char *eta : {"1.2", "1.35"}) {
    CsphSim *sim = MakeSim(std::string(kGas) + kPeriodicBox +
                           " -csph_dx 0.02 -csph_nbodies 1 -csph_body0_rho 1 -csph_body0_p 1 -csph_volume_relax 8"
                           " -csph_eta " +
                           eta);
    REQUIRE(sim);
    INFO("eta " << eta);
    CHECK(MaxScaledRate(sim, 1.0) < 1e-12); // c = sqrt(1.4) ~ 1: the strain rate times h, like every other slot
    CsphSimDestroy(&sim);
  }
  std::vector<double> x0, x1;
  const std::string   solid = " -csph_geometry planar -csph_dx 0.03 -csph_nbodies 1 -csph_body0_shape disk"
                              " -csph_body0_centre 0,0 -csph_body0_radius 0.3 -csph_body0_rho 1 -csph_body0_e 0" +
                            SolidOptions("elastic");
  CsphSim *s0 = MakeSim(solid + " -csph_volume_relax 0"), *s1 = MakeSim(solid + " -csph_volume_relax 8");
  REQUIRE(s0);
  REQUIRE(s1);
  const auto f0 = PerturbedRhs(s0, x0), f1 = PerturbedRhs(s1, x1);
  REQUIRE(f0.size() == f1.size());
  size_t differ = 0;
  for (size_t i = 0; i < f0.size(); i++) differ += f0[i] != f1[i];
  CHECK(differ == 0);
  CsphSimDestroy(&s0);
  CsphSimDestroy(&s1);
}

TEST_CASE("a wall r = R conserves total energy per RHS: its mirror pairs share one weight", "[conservation][wall]")
{
  // docs/method-notes.md 4: a's pair with the image b' of b and b's pair with a's image are mirror
  // images (the same P*, U*); the scheme's own weights differ by O(r_a - r_b) across r = R, their mean
  // in the energy and axial terms cancels the two. The box touches the wall r = 2.2. The axial force
  // keeps the background pressure at the own weights (a state at rest stays so), so z-momentum is
  // exact with -csph_axis_background 0 only; -csph_axis_energy blend keeps the own weights (the leak).
  double rel[3];
  for (const char *variant : kVariants)
    for (const char *scheme : {"harmonic", "arithmetic", "geometric"})
      for (const char *mode : {"", " -csph_axis_background 0", " -csph_axis_energy blend"}) {
        CsphSim *sim = MakeSim(Blob("axisymmetric", scheme) + variant + mode +
                               " -csph_domain 0,2.2,-1,1 -csph_bc_xhi wall -csph_bc_ylo none -csph_bc_yhi none");
        REQUIRE(sim);
        Perturb(sim);
        Imbalance(sim, rel);
        INFO(scheme << variant << mode << ": z-momentum " << rel[1] << ", energy " << rel[2]);
        if (std::string(mode).find("blend") != std::string::npos) {
          CHECK(rel[2] > 1e-8); // measured 2.9e-6 ... 2.2e-5: the test sees the leak
        } else {
          CHECK(rel[2] < 1e-13); // round-off of ~10^4 pair terms, as above
          if (*mode) CHECK(rel[1] < 1e-13);
        }
        CsphSimDestroy(&sim);
      }
}

TEST_CASE("parshikov2000 does not conserve: its imbalance is reported", "[conservation]")
{
  double   rel[3];
  CsphSim *sim = MakeSim(Blob("axisymmetric", "parshikov2000"));
  REQUIRE(sim);
  Perturb(sim);
  Imbalance(sim, rel);
  PetscPrintf(PETSC_COMM_WORLD, "parshikov2000 relative imbalance per RHS: z-momentum %.3e, energy %.3e\n", rel[1],
              rel[2]);
  // its pair factor 2/r_b is not symmetric (condition 1 fails): far above round-off
  CHECK(rel[1] > 1e-6);
  CHECK(rel[2] > 1e-6);
  CsphSimDestroy(&sim);
}

TEST_CASE("total z-momentum and energy stay conserved over TS steps", "[conservation][ts]")
{
  for (const char *ts : {"-ts_type ssp -csph_reconstruction none -csph_correction none",
                         "-ts_type rk -ts_rk_type 3bs -ts_adapt_type basic", "-ts_type ssp"}) {
    std::string opts = Blob("axisymmetric", "harmonic") +
                       " -csph_t_end 0.05 -csph_snapshots 1 -csph_output test-output/conservation " + ts;
    CsphSim          *sim = RunPerturbed(opts);
    const CsphTotals &t0 = sim->out.tot0, &t1 = sim->out.tot_last;
    const double      ps = std::sqrt(2 * t0.mass * t0.energy);
    INFO(ts << ": " << sim->ti.loop.step << " steps");
    CHECK(sim->ti.loop.step > 5);
    CHECK(std::fabs(t1.mom[1] - t0.mom[1]) / ps < 1e-13);
    CHECK(std::fabs(t1.energy - t0.energy) / t0.energy < 1e-13);
    // masses are constants: only the summation order (migration) can change the total
    CHECK(std::fabs(t1.mass - t0.mass) / t0.mass < 1e-14);
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("internal-energy form and two-shock solver keep the pair exchange conservative per RHS",
          "[conservation][energy]")
{
  // -csph_energy internal evolves e with de = dE - U.dU: sum m (de + U.dU) is the total-energy
  // balance and must vanish to round-off like the total form's sum m dE (docs/method-notes.md 9)
  for (const char *variant : kVariants)
    for (const char *extra :
         {" -csph_energy internal", " -csph_energy internal -csph_riemann shock", " -csph_riemann shock"}) {
      CsphSim *sim = MakeSim(Blob("axisymmetric", "harmonic") + variant + extra);
      REQUIRE(sim);
      const bool          internal = sim->ph.energy == CSPH_ENERGY_INTERNAL;
      const Slots         S(sim);
      std::vector<double> x;
      auto                f    = PerturbedRhs(sim, x);
      double              s[4] = {0, 0, 0, 0};
      for (PetscInt i = 0; i < NOwn(sim); i++) {
        const double m = Mass(sim, i), *fi = &f[i * S.bs], *xi = &x[i * S.bs];
        const double dE = fi[S.E] + (internal ? xi[S.ux] * fi[S.ux] + xi[S.uy] * fi[S.uy] : 0.0);
        s[0] += m * fi[S.uy];
        s[1] += std::fabs(m * fi[S.uy]);
        s[2] += m * dE;
        s[3] += std::fabs(m * dE);
      }
      GlobalSum(s, 4);
      INFO(variant << extra << ": z-momentum " << std::fabs(s[0]) / s[1] << ", energy " << std::fabs(s[2]) / s[3]);
      CHECK(std::fabs(s[0]) / s[1] < 1e-13);
      CHECK(std::fabs(s[2]) / s[3] < 1e-13);
      CsphSimDestroy(&sim);
    }
}

// A perturbed gas on the axis: every particle near r = 0 is in the axis zone or its blend.
static std::string AxisBlob(const char *extra)
{
  return std::string(kGas) + " -csph_geometry axisymmetric -csph_scheme harmonic -csph_dx 0.02" +
         " -csph_domain 0,0.4,0,0.2 -csph_bc_ylo periodic -csph_bc_yhi periodic -csph_nbodies 1" +
         " -csph_body0_box 0,0.4,0,0.2 -csph_body0_rho 1 -csph_body0_p 1" + extra;
}

TEST_CASE("the axis zone conserves total energy and z-momentum per RHS with -csph_axis_energy exchange",
          "[conservation][axis]")
{
  // docs/method-notes.md 4: with the scheme's symmetric pair factor in every energy and axial
  // momentum exchange and no energy source, sum m dE and sum m dU^z vanish (mirror pairs: the pair
  // a-b' and its image b-a' cancel, the self-image pair does no work and has no axial force).
  // Strain and radial momentum are those of the blend. Mode 1 gives the axial force no background
  // pressure (exact z-momentum); mode 2 is the default, whose background (the lowest pressure,
  // here about 1) acts with the f = 1 factor: energy stays exact, z-momentum does not.
  for (const char *variant : kVariants)
    for (const char *energy : {" -csph_energy total", " -csph_energy internal", " -csph_energy dual"}) {
      double              s[3][4];
      std::vector<double> fz[3];
      for (int mode = 0; mode < 3; mode++) {
        CsphSim *sim = MakeSim(AxisBlob(variant) + energy +
                               (mode == 0   ? " -csph_axis_energy blend"
                                : mode == 1 ? " -csph_axis_energy exchange -csph_axis_background 0"
                                            : " -csph_axis_energy exchange"));
        REQUIRE(sim);
        const Slots         S(sim);
        std::vector<double> x;
        auto                f        = PerturbedRhs(sim, x);
        const bool          internal = sim->ph.energy == CSPH_ENERGY_INTERNAL;
        double              zone     = 0;
        for (int k = 0; k < 4; k++) s[mode][k] = 0;
        for (PetscInt i = 0; i < NOwn(sim); i++) {
          const double m = Mass(sim, i), *fi = &f[i * S.bs], *xi = &x[i * S.bs];
          const double dE = fi[S.E] + (internal ? xi[S.ux] * fi[S.ux] + xi[S.uy] * fi[S.uy] : 0.0);
          if (S.eint >= 0) // the dual form's e: the same exchange, de = dE - U.dU
            CHECK(std::fabs(fi[S.eint] - (fi[S.E] - xi[S.ux] * fi[S.ux] - xi[S.uy] * fi[S.uy])) <
                  1e-12 * (1 + std::fabs(fi[S.E])));
          s[mode][0] += m * fi[S.uy];
          s[mode][1] += std::fabs(m * fi[S.uy]);
          s[mode][2] += m * dE;
          s[mode][3] += std::fabs(m * dE);
          zone = std::fmax(zone, Rec(sim, i).beta);
          fz[mode].push_back(fi[S.uy]);
          fz[mode].push_back(fi[S.ux]);
          fz[mode].push_back(fi[S.eps]);
        }
        GlobalSum(s[mode], 4);
        CHECK(GlobalMax(zone) == 1.0);
        CsphSimDestroy(&sim);
      }
      INFO(variant << energy << ": energy imbalance blend " << std::fabs(s[0][2]) / s[0][3] << ", exchange "
                   << std::fabs(s[1][2]) / s[1][3]);
      INFO("z-momentum imbalance blend " << std::fabs(s[0][0]) / s[0][1] << ", exchange "
                                         << std::fabs(s[1][0]) / s[1][1]);
      INFO("default background: energy " << std::fabs(s[2][2]) / s[2][3] << ", z-momentum "
                                         << std::fabs(s[2][0]) / s[2][1]);
      CHECK(std::fabs(s[0][2]) / s[0][3] > 1e-6); // the talk's switch does not conserve
      CHECK(std::fabs(s[1][2]) / s[1][3] < 1e-13);
      CHECK(std::fabs(s[2][2]) / s[2][3] < 1e-13);
      CHECK(std::fabs(s[0][0]) / s[0][1] > 1e-6);
      CHECK(std::fabs(s[1][0]) / s[1][1] < 1e-13);
      CHECK(std::fabs(s[2][0]) / s[2][1] > 1e-6);
      // radial momentum and strain are untouched by the option (bit for bit)
      for (int mode = 1; mode < 3; mode++) {
        REQUIRE(fz[0].size() == fz[mode].size());
        for (size_t k = 1; k < fz[0].size(); k += 3) CHECK(fz[0][k] == fz[mode][k]);
        for (size_t k = 2; k < fz[0].size(); k += 3) CHECK(fz[0][k] == fz[mode][k]);
      }
    }
}

TEST_CASE("the dual energy form conserves total energy over TS steps next to the axis", "[conservation][ts][axis]")
{
  // -csph_axis_energy exchange makes the pair exchange conservative; the internal form then loses
  // the RK error of the kinetic energy (E - U^2/2 is not what it evolves), the dual form keeps E
  for (const char *energy : {"internal", "dual"}) {
    std::string opts =
      AxisBlob(" -csph_t_end 0.03 -csph_snapshots 1 -csph_output test-output/conservation_axis -csph_energy ") + energy;
    CsphSim          *sim = RunPerturbed(opts);
    const CsphTotals &t0 = sim->out.tot0, &t1 = sim->out.tot_last;
    const double      drift = std::fabs(t1.energy - t0.energy) / t0.energy;
    PetscPrintf(PETSC_COMM_WORLD, "axis blob, -csph_energy %s: %d steps, energy drift %.3e\n", energy,
                (int)sim->ti.loop.step, drift);
    CHECK(sim->ti.loop.step > 5);
    if (std::string(energy) == "dual") CHECK(drift < 1e-13);
    else CHECK(drift > 1e-12); // the RK error the dual form removes
    CsphSimDestroy(&sim);
  }
}

TEST_CASE("a cold gas in uniform motion keeps its density and velocity in every variant", "[uniform][cold]")
{
  // Z = 0 on both sides (e = 0, P = 0): the contact moves with the mean velocity. The corrected
  // strain (eq. 15) once used a zero contact velocity there, compressing Noh's inflow to 17x
  // instead of 1 + t/r; the rates must vanish to round-off (scaled by h / |U|)
  for (const char *variant : kVariants)
    for (const char *riemann : {" -csph_riemann acoustic", " -csph_riemann shock"}) {
      std::string opts =
        std::string(kGas) + variant + riemann +
        " -csph_geometry planar -csph_dx 0.01 -csph_domain 0,0.2,0,0.2 -csph_bc_xlo periodic -csph_bc_xhi periodic"
        " -csph_bc_ylo periodic -csph_bc_yhi periodic -csph_nbodies 1 -csph_body0_box 0,0.2,0,0.2 -csph_body0_rho 1 "
        "-csph_body0_e 0 -csph_body0_velocity 0.3,-0.2";
      CsphSim *sim = MakeSim(opts);
      REQUIRE(sim);
      INFO(variant << riemann);
      CHECK(MaxScaledRate(sim, 0.36) < 1e-12); // |U| = 0.36
      CsphSimDestroy(&sim);
    }
}

TEST_CASE("a gas at rest on a graded lattice stays at rest next to the axis", "[uniform][axis][graded]")
{
  // Square shells about the origin, spacing dx out to R0 = 57 dx and growing 1/57 per shell beyond
  // (docs/method-notes.md 14; cases/graded_rest.opts at 1/6 of its size), r-z, walls on shell edges.
  // The rows next to the axis sit at radii that differ above and below a particle, and the zone's
  // symmetric axial factor (which weights a neighbour by its radius) pushes the first column along
  // the axis unless the background pressure takes the f = 1 factor (docs/method-notes.md 4).
  // Measured past the seam at R0 (R > R0 + 5 dx): without the background the residual next to the
  // axis is several times the lattice's own residual away from it; with it, below that: the bound
  // is that the zone is no worse than the bulk.
  const char *edge = "0.9604372429573028"; // 0.57 (1 + 1/57)^30: the outer edge of shell 86
  double      near[2], away[2];
  for (int mode = 0; mode < 2; mode++) {
    CsphSim *sim = MakeSim(std::string(kGas) + " -csph_geometry axisymmetric -csph_dx 0.01 -csph_domain 0," + edge +
                           ",0," + edge + " -csph_bc_ylo wall -csph_bc_xhi wall -csph_bc_yhi wall -csph_nbodies 1" +
                           " -csph_body0_box 0," + edge + ",0," + edge + " -csph_body0_grade 0,0,0.57" +
                           " -csph_body0_rho 1 -csph_body0_p 1" + (mode ? " -csph_axis_background 0" : ""));
    REQUIRE(sim);
    auto                   f = Rhs(sim);
    const CsphStateLayout &L = sim->P.layout;
    near[mode] = away[mode] = 0;
    for (PetscInt i = 0; i < NOwn(sim); i++) {
      const CsphPart &p = Rec(sim, i);
      const double    c = p.Z / p.rho, a = std::hypot(f[i * L.bs + L.u], f[i * L.bs + L.u + 1]) * p.h / (c * c);
      const double    R = std::fmax(p.x[0], p.x[1]);
      if (R < 0.62 || R > 0.9) continue; // past the seam at R0, short of the outer walls
      if (p.x[0] < 3 * p.h) near[mode] = std::fmax(near[mode], a);
      else away[mode] = std::fmax(away[mode], a);
    }
    MPI_Allreduce(MPI_IN_PLACE, &near[mode], 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &away[mode], 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    CsphSimDestroy(&sim);
  }
  PetscPrintf(PETSC_COMM_WORLD,
              "graded lattice at rest, largest |dU/dt| h/c^2: next to the axis %.3e (no background %.3e), away "
              "%.3e\n",
              near[0], near[1], away[0]);
  CHECK(away[0] == away[1]); // the background only acts in the zone
  CHECK(near[0] <= away[0]);
  CHECK(near[1] > away[1]);
}

// A near-vacuum particle at the h cap: rho 1e-6 of the gas around it at the same pressure (e 1e6
// times), in a periodic planar gas at rest and in uniform expansion U = x - x_c (div U = 2). Its own
// V = m/(g rho) is 1e6 lattice cells; as a kernel weight it gave each neighbour a force and a strain
// rate of the order of 1e6 pair terms (the blast centre's failure, docs/method-notes.md 17). At the
// cap it weighs with the volume its h holds, and its neighbours see a gas with one weak particle.
TEST_CASE("a near-vacuum particle at the h cap does not drive its neighbours", "[cap]")
{
  for (const char *variant : kVariants)
    for (double alpha : {0.0, 1.0}) {
      // lattice h = 1.35 dx = 0.0135 (the default eta); the cap 0.014 holds only the vacuum particle
      CsphSim *sim = MakeSim(std::string(kGas) + variant + kPeriodicBox +
                             " -csph_dx 0.01 -csph_nbodies 1 -csph_body0_rho 1 -csph_body0_p 1 -csph_h_max 0.014 "
                             "-csph_h_max_weight held");
      REQUIRE(sim);
      State       s = GetState(sim);
      const Slots S(sim);
      for (PetscInt i = 0; i < s.n; i++) {
        PetscReal   *x  = &s.x[i * S.bs];
        const double dx = x[S.x] - 0.205, dy = x[S.y] - 0.205, e = 2.5; /* P = 0.4 rho e = 1 */
        x[S.ux]          = alpha * dx;
        x[S.uy]          = alpha * dy;
        const bool   vac = std::fabs(dx) < 0.004 && std::fabs(dy) < 0.004; /* the particle at (0.205, 0.205) */
        const double ev = vac ? 1e6 * e : e, k = 0.5 * (x[S.ux] * x[S.ux] + x[S.uy] * x[S.uy]);
        if (vac) x[S.eps] = std::log(1e6);
        x[S.E] = ev + (sim->ph.energy == CSPH_ENERGY_INTERNAL ? 0.0 : k);
        if (S.eint >= 0) x[S.eint] = ev;
      }
      RestoreState(sim, s);
      auto   f     = Rhs(sim);
      double force = 0, strain = 0;
      for (PetscInt i = 0; i < NOwn(sim); i++) {
        const CsphPart &p = Rec(sim, i);
        // away from the box's edges, where the periodic images' velocities jump
        if (p.rho < 1e-3 || std::fabs(p.x[0] - 0.205) > 0.12 || std::fabs(p.x[1] - 0.205) > 0.12) continue;
        // h |dU/dt| / (P/rho) (the pressure is uniform: dU/dt = 0), and |d eps/dt - div U| / div U
        // (alpha = 1) or h |d eps/dt| / c (rest)
        force  = std::fmax(force, std::hypot(f[i * S.bs + S.ux], f[i * S.bs + S.uy]) * p.h);
        strain = std::fmax(strain, alpha > 0 ? std::fabs(f[i * S.bs + S.eps] - 2.0) / 2.0
                                             : std::fabs(f[i * S.bs + S.eps]) * p.h);
      }
      force  = GlobalMax(force);
      strain = GlobalMax(strain);
      INFO(variant << " alpha " << alpha << ": force " << force << ", strain " << strain);
      // measured with the volume the cap holds: force 0.026-0.032, strain at most 0.09 (one of the
      // ~12 neighbours weakened); with the particle's own V as its weight force 2.8e5-5.6e5 and, in
      // expansion, strain 3.9e4-1.2e5 (MUSCL). Bounds: 3 times the measured
      CHECK(force < 0.1);
      CHECK(strain < 0.3);
      CsphSimDestroy(&sim);
    }
}

// The blob with U = G x and the deformation gradient F = I + D everywhere (D null: F random per particle)
static CsphSim *LinearBlobF(const std::string &opts, const PetscReal G[2][2], const PetscReal *D)
{
  CsphSim *sim = MakeSim(Blob("planar", "harmonic") + opts);
  if (sim && sim->P.layout.stretch < 0) CsphSimDestroy(&sim); // the option did not add F: fail the REQUIRE
  if (!sim) return nullptr;
  const Slots S(sim);
  const int   st = (int)sim->P.layout.stretch;
  State       x  = GetState(sim);
  for (PetscInt i = 0; i < x.n; i++) {
    PetscReal *r = &x.x[i * S.bs];
    for (int a = 0; a < 2; a++) r[S.ux + a] = G[a][0] * r[S.x] + G[a][1] * r[S.y];
    for (int k = 0; k < 4; k++) r[st + k] = D ? D[k] : 0.6 * Hash(Id(sim, i), 4 + k);
  }
  Redistribute(sim, x);
  return sim;
}

// The blob perturbed, its deformation gradient F random per particle (so are h and, with -csph_h_aniso, the kernel's
// shape): the pairs exchange momentum and energy exactly, to 1e-13 as the other conservative terms
static void CheckConservedRandomF(const std::string &opts)
{
  double   rel[3];
  CsphSim *sim = MakeSim(Blob("planar", "harmonic") + opts);
  REQUIRE(sim);
  const Slots S(sim);
  const int   st = (int)sim->P.layout.stretch;
  REQUIRE(st >= 0);
  Perturb(sim);
  State x = GetState(sim);
  for (PetscInt i = 0; i < x.n; i++)
    for (int k = 0; k < 4; k++) x.x[i * S.bs + st + k] = 0.6 * Hash(Id(sim, i), 4 + k);
  Redistribute(sim, x);
  Imbalance(sim, rel);
  INFO(opts << ": x-momentum " << rel[0] << ", energy " << rel[2]);
  CHECK(rel[0] < 1e-13);
  CHECK(rel[2] < 1e-13);
  CsphSimDestroy(&sim);
}

TEST_CASE("-csph_h_stretch: F follows a linear velocity field, h the lattice's largest stretch, momentum and energy "
          "exact",
          "[stretch]")
{
  // docs/method-notes.md 7f. The factor sigma_max / sqrt(det F): 2 for F = diag(4, 1), the golden ratio for a simple
  // shear F = [[1, 1], [0, 1]] (C = F^T F has eigenvalues (3 +- sqrt 5)/2, det F = 1), 1 for a rotation.
  const PetscReal D1[4] = {3, 0, 0, 0}, D2[4] = {0, 1, 0, 0}, c = std::cos(0.7), s = std::sin(0.7);
  const PetscReal D3[4] = {c - 1, -s, s, c - 1};
  CHECK(CsphStretchFactor(D1) == Approx(2.0).epsilon(1e-14));
  CHECK(CsphStretchFactor(D2) == Approx(0.5 * (1 + std::sqrt(5.0))).epsilon(1e-14));
  CHECK(CsphStretchFactor(D3) == Approx(1.0).epsilon(1e-14));
  CHECK(CsphStretchH(D1, 1.35, 1.2) == 1.2); // the cap
  // On the blob with U = G x and F = diag(4, 1) everywhere: the corrected gradient of a linear field is exact, so
  // dF/dt = G F to round-off, and h = eta sqrt(S) 2 kappa / (2 eta) (CsphStretchH: the long spacing 2 sqrt(S)
  // within 2h/kappa; below the cap 3)
  const PetscReal G[2][2] = {{0.3, 0.1}, {-0.2, 0.05}};
  CsphSim        *sim     = LinearBlobF(" -csph_h_stretch 3", G, D1);
  REQUIRE(sim);
  const Slots S(sim);
  const int   st   = (int)sim->P.layout.stretch;
  auto        f    = Rhs(sim);
  double      emax = 0, hdev = 0;
  PetscInt    exact = 0;
  for (PetscInt i = 0; i < NOwn(sim); i++) {
    const CsphPart &p = Rec(sim, i);
    const CsphGrad &g = sim->rhs.gu[i];
    hdev              = std::max(hdev, std::fabs(p.h / (sim->ph.eta * sim->ph.geom->size(p.V, p.r)) -
                                                 2.0 * CSPH_STRETCH_KAPPA / (2.0 * sim->ph.eta)));
    double gerr       = 0;
    for (int a = 0; a < 2; a++)
      for (int b = 0; b < 2; b++) {
        gerr              = std::max(gerr, std::fabs(g.g[CSPH_Q_U + a][b] - G[a][b]));
        const double want = g.g[CSPH_Q_U + a][0] * (D1[b] + (b == 0)) + g.g[CSPH_Q_U + a][1] * (D1[2 + b] + (b == 1));
        emax              = std::max(emax, std::fabs(f[i * S.bs + st + 2 * a + b] - want));
      }
    exact += gerr < 1e-12;
  }
  INFO("largest error of dF/dt " << emax << ", of h / (eta sqrt S) against 2 kappa / (2 eta) " << hdev
                                 << "; exact gradients " << exact << " of " << NOwn(sim));
  CHECK(emax < 1e-15);           // dF/dt = (grad U) F with the pass's own gradient
  CHECK(exact >= NOwn(sim) - 4); // ... exact for the linear field but at body 1's four corners (the clamp)
  CHECK(hdev < 1e-14);
  CHECK(std::fabs(CsphStretchH(D1, 1.35, 3.0) - 2.0 * 1.76 / 2.7) < 1e-15); // 1.30: above the isotropic h
  {
    const PetscReal D4[4] = {1.25, 0, 0, 0}; // F = diag(2.25, 1), f = 1.5: within the isotropic h's reach (Sod's)
    CHECK(CsphStretchH(D4, 1.35, 3.0) == 1.0);
  }
  CsphSimDestroy(&sim);
  // F different per particle (so is h): the pairs still exchange momentum and energy exactly
  for (const char *variant : {" -csph_correction none", " -csph_correction kgc"})
    CheckConservedRandomF(std::string(variant) + " -csph_h_stretch 3");
}

TEST_CASE("-csph_h_aniso: the elliptic kernel's axes from F, exact corrected gradients, momentum and energy exact",
          "[stretch]")
{
  // docs/method-notes.md 7g. F = diag(4, 1): axis ratio 4 along x; a simple shear [[1, 1], [0, 1]]: s1/s2 = the
  // golden ratio squared; a rotation: 1; the cap holds the ratio
  const PetscReal D1[4] = {3, 0, 0, 0}, D2[4] = {0, 1, 0, 0}, c = std::cos(0.7), s = std::sin(0.7);
  const PetscReal D3[4] = {c - 1, -s, s, c - 1};
  PetscReal       v[2], G[3];
  CHECK(CsphAnisoRatio(D1, 8.0, v) == Approx(4.0).epsilon(1e-14));
  CHECK(std::fabs(std::fabs(v[0]) - 1.0) < 1e-14);
  CHECK(CsphAnisoRatio(D2, 8.0, v) == Approx(0.5 * (3 + std::sqrt(5.0))).epsilon(1e-13));
  CHECK(CsphAnisoRatio(D3, 8.0, v) == Approx(1.0).epsilon(1e-12));
  CHECK(CsphAnisoRatio(D1, 2.5, v) == 2.5);
  CsphAnisoG(D1, 8.0, 2.0, G); // semi-axes 2 along x and 2/4 along y
  CHECK(G[0] == Approx(0.5).epsilon(1e-14));
  CHECK(std::fabs(G[1]) < 1e-15);
  CHECK(G[2] == Approx(2.0).epsilon(1e-14));
  // a linear velocity field on the blob with F random per particle: the corrected gradient is exact for any kernel
  // shape, and the pairs exchange momentum and energy exactly (the pair's G is the mean of the two)
  const PetscReal Gu[2][2] = {{0.3, 0.1}, {-0.2, 0.05}};
  for (const char *form : {" -csph_h_aniso_form pairline", " -csph_h_aniso_form gradient"}) {
    CsphSim *sim = LinearBlobF(std::string(" -csph_h_aniso 4") + form, Gu, nullptr);
    REQUIRE(sim);
    auto     f     = Rhs(sim);
    PetscInt exact = 0;
    for (PetscInt i = 0; i < NOwn(sim); i++) {
      const CsphGrad &g    = sim->rhs.gu[i];
      double          gerr = 0;
      for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) gerr = std::max(gerr, std::fabs(g.g[CSPH_Q_U + a][b] - Gu[a][b]));
      exact += gerr < 1e-12;
    }
    INFO(form << ": exact gradients " << exact << " of " << NOwn(sim));
    CHECK(exact >= NOwn(sim) - 4); // but at body 1's four corners (the clamp), as in the isotropic test
    CsphSimDestroy(&sim);
    for (const char *variant : {" -csph_reconstruction none", " -csph_reconstruction muscl"})
      CheckConservedRandomF(std::string(variant) + " -csph_h_aniso 4" + form);
  }
}
