// Test helpers: build a simulation from an options string, evaluate its RHS.
#pragma once
#include <catch2/catch.hpp>
#include <csph/sim.h>
#include <csph/stress.h>
#include <cmath>
#include <vector>
#include <string>

// Fresh options database + simulation (particles generated, decomposed, halo built).
inline CsphSim *MakeSim(const std::string &opts)
{
  CsphSim *sim = nullptr;
  PetscOptionsClear(nullptr);
  PetscOptionsInsertString(nullptr, opts.c_str());
  if (CsphSimCreate(PETSC_COMM_WORLD, &sim) || CsphSimSetFromOptions(sim) || CsphSimSetUp(sim)) return nullptr;
  return sim;
}

// Offsets of the state row (include/csph/state.h)
struct Slots {
  int x, y, ux, uy, eps, E, eint, bs;
  explicit Slots(const CsphSim *sim)
  {
    const CsphStateLayout &L = sim->P.layout;
    x = (int)L.x, y = (int)L.x + 1, ux = (int)L.u, uy = (int)L.u + 1, eps = (int)L.eps, E = (int)L.E,
    eint = (int)L.eint, bs = (int)L.bs;
  }
};

struct State {
  PetscReal *x = nullptr;
  PetscInt   n = 0;
};

inline State GetState(CsphSim *sim)
{
  State s;
  DMSwarmGetLocalSize(sim->P.sw, &s.n);
  DMSwarmGetField(sim->P.sw, "state", nullptr, nullptr, (void **)&s.x);
  return s;
}
inline void RestoreState(CsphSim *sim, State &s)
{
  DMSwarmRestoreField(sim->P.sw, "state", nullptr, nullptr, (void **)&s.x);
}

// A planar gas box of 0.4 x 0.4 periodic on all four sides, filled by body 0
static const char *const kPeriodicBox =
  " -csph_geometry planar -csph_domain 0,0.4,0,0.4 -csph_bc_xlo periodic -csph_bc_xhi periodic -csph_bc_ylo periodic"
  " -csph_bc_yhi periodic -csph_body0_box 0,0.4,0,0.4";

// After the state rows s were changed: the step check (largest h, for the coarse cells), then a new
// decomposition and halo for them
inline void Redistribute(CsphSim *sim, State &s)
{
  CsphDeriveCtx dctx;
  CsphConstants k;
  CsphSimDeriveCtx(sim, &dctx);
  CsphParticlesGetConstants(&sim->P, &k);
  CsphStepCheck(&sim->ti, &dctx, &sim->dom, s.n, s.x, &k, 0.0);
  CsphParticlesRestoreConstants(&sim->P, &k);
  RestoreState(sim, s);
  REQUIRE(CsphSimRedistribute(sim) == 0);
}

// Owned particles, their records (after an RHS) and constants
inline PetscInt NOwn(const CsphSim *sim)
{
  return sim->halo.nown;
}
inline const CsphPart &Rec(const CsphSim *sim, PetscInt i)
{
  return sim->rhs.rec.p[i];
}
inline PetscReal Mass(const CsphSim *sim, PetscInt i)
{
  return sim->rhs.k.mass[i];
}
inline PetscInt Id(const CsphSim *sim, PetscInt i)
{
  return sim->rhs.k.id[i];
}

// RHS of the owned particles for the current swarm state. The evaluation must succeed: an RHS
// that rejected its state (F = 0) would make every equilibrium test pass.
inline std::vector<PetscReal> Rhs(CsphSim *sim)
{
  State                  s = GetState(sim);
  std::vector<PetscReal> f((size_t)s.n * sim->P.layout.bs, 0.0);
  sim->rhs.fail.set   = PETSC_FALSE;
  PetscErrorCode ierr = CsphRHSEvaluate(&sim->rhs, s.x, f.data());
  RestoreState(sim, s);
  REQUIRE(ierr == 0);
  INFO("RHS rejected its state: " << sim->rhs.fail.what);
  REQUIRE(!sim->rhs.fail.set);
  return f;
}

// Deterministic pseudo-random numbers in [-1, 1] from a particle id.
inline double Hash(long id, int k)
{
  unsigned long long z = (unsigned long long)id * 0x9E3779B97F4A7C15ULL +
                         (unsigned long long)(k + 1) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return 2.0 * (double)(z >> 11) / 9007199254740992.0 - 1.0;
}

// A Mie-Grueneisen solid in nondimensional units (rho0 = c0 = 1, G = 0.5), of the given strength
// model (elastic_plastic: Y = 0.05)
inline std::string SolidOptions(const char *strength)
{
  return std::string(" -csph_materials solid -csph_material_solid_eos miegruneisen -csph_material_solid_rho0 1"
                     " -csph_material_solid_c0 1 -csph_material_solid_s 1.5 -csph_material_solid_Gamma0 2"
                     " -csph_material_solid_strength ") +
         strength + " -csph_material_solid_shear_modulus 0.5 -csph_progress 0" +
         (std::string(strength) == "elastic_plastic" ? " -csph_material_solid_yield 0.05" : "");
}

// Integrates the Jaumann rate dS/dt of a fixed velocity gradient g (no hoop rate) over time T in
// n classical RK4 steps
inline void StressRK4(double G, double S[CSPH_NSYM], const double g[CSPH_DIM * CSPH_DIM], double T, int n)
{
  const double dt = T / n;
  for (int s = 0; s < n; s++) {
    double k1[CSPH_NSYM], k2[CSPH_NSYM], k3[CSPH_NSYM], k4[CSPH_NSYM], t[CSPH_NSYM];
    CsphStressRate(G, S, g, 0.0, k1);
    for (int c = 0; c < CSPH_NSYM; c++) t[c] = S[c] + 0.5 * dt * k1[c];
    CsphStressRate(G, t, g, 0.0, k2);
    for (int c = 0; c < CSPH_NSYM; c++) t[c] = S[c] + 0.5 * dt * k2[c];
    CsphStressRate(G, t, g, 0.0, k3);
    for (int c = 0; c < CSPH_NSYM; c++) t[c] = S[c] + dt * k3[c];
    CsphStressRate(G, t, g, 0.0, k4);
    for (int c = 0; c < CSPH_NSYM; c++) S[c] += dt / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
  }
}

// Largest |rate| of everything but the position (velocity, strain, energy, stress), times h, over
// all ranks: round-off when a state is exactly in equilibrium
inline double MaxRateTimesH(CsphSim *sim)
{
  auto                   f   = Rhs(sim);
  const CsphStateLayout &L   = sim->P.layout;
  double                 big = 0;
  for (PetscInt i = 0; i < NOwn(sim); i++)
    for (PetscInt c = L.u; c < L.bs; c++) big = std::fmax(big, std::fabs(f[i * L.bs + c]) * Rec(sim, i).h);
  MPI_Allreduce(MPI_IN_PLACE, &big, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return big;
}

// Relative imbalance per RHS of sum_a m_a dQ_a/dt over all ranks, Q = each velocity component then
// E (rel[CSPH_DIM]): |sum| / sum |terms|, round-off for an exact pair exchange
inline void Imbalance(CsphSim *sim, double rel[CSPH_DIM + 1])
{
  auto                   f                     = Rhs(sim);
  const CsphStateLayout &L                     = sim->P.layout;
  double                 s[2 * (CSPH_DIM + 1)] = {0};
  for (PetscInt i = 0; i < NOwn(sim); i++)
    for (int k = 0; k <= CSPH_DIM; k++) {
      const double t = Mass(sim, i) * f[i * L.bs + (k < CSPH_DIM ? L.u + k : L.E)];
      s[k] += t;
      s[CSPH_DIM + 1 + k] += std::fabs(t);
    }
  MPI_Allreduce(MPI_IN_PLACE, s, 2 * (CSPH_DIM + 1), MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  for (int k = 0; k <= CSPH_DIM; k++) rel[k] = std::fabs(s[k]) / s[CSPH_DIM + 1 + k];
}
