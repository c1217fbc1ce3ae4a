// Test helpers: build a simulation from an options string, evaluate its RHS.
#pragma once
#include <catch2/catch.hpp>
#include <csph/sim.h>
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
