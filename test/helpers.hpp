// Test helpers: build a simulation from an options string, evaluate its RHS.
#pragma once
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

struct State {
  PetscReal *x = nullptr;
  PetscInt   n = 0;
};

inline State GetState(CsphSim *sim)
{
  State s;
  DMSwarmGetLocalSize(sim->sw, &s.n);
  DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, nullptr, nullptr, (void **)&s.x);
  return s;
}
inline void RestoreState(CsphSim *sim, State &s) { DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, nullptr, nullptr, (void **)&s.x); }

// RHS of the owned particles for the current swarm state.
inline std::vector<PetscReal> Rhs(CsphSim *sim)
{
  State                  s = GetState(sim);
  std::vector<PetscReal> f((size_t)s.n * CSPH_NSTATE, 0.0);
  CsphRHSLocal(sim, s.x, f.data());
  RestoreState(sim, s);
  return f;
}

// Deterministic pseudo-random numbers in [-1, 1] from a particle id.
inline double Hash(long id, int k)
{
  unsigned long long z = (unsigned long long)id * 0x9E3779B97F4A7C15ULL + (unsigned long long)(k + 1) * 0xBF58476D1CE4E5B9ULL;
  z                    = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z                    = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return 2.0 * (double)(z >> 11) / 9007199254740992.0 - 1.0;
}
