/* The simulation: the parts of a run composed in the order the data flows, options -> scene ->
   swarm -> RHS -> TS -> output. main.c only creates it, runs it and destroys it; the tests
   build one from an options string. */
#ifndef CSPH_SIM_H
#define CSPH_SIM_H
#include <csph/options.h>
#include <csph/scene.h>
#include <csph/integrator.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct CsphSim {
  MPI_Comm       comm;
  PetscMPIInt    rank, size;
  PetscBool      help;
  CsphPhysics    ph;    /* geometry, scheme, solvers, materials */
  CsphDomain     dom;   /* box and boundaries */
  CsphScene      scene; /* bodies */
  CsphParticles  P;     /* swarm and state layout */
  CsphPartition  part;  /* coarse cells, owners, balance */
  CsphHalo       halo;
  CsphRHS        rhs;
  CsphIntegrator ti; /* TS, time loop state, last good state */
  CsphOutput     out;
  PetscLogStage  st_setup, st_run;
} CsphSim;

PETSC_EXTERN PetscErrorCode CsphSimCreate(MPI_Comm comm, CsphSim **sim);
/* Every option, validated; -help lists them all with their defaults. */
PETSC_EXTERN PetscErrorCode CsphSimSetFromOptions(CsphSim *sim);
/* Particles (scene or checkpoint), checked, decomposed, halo built. */
PETSC_EXTERN PetscErrorCode CsphSimSetUp(CsphSim *sim);
/* Prepares the output folder (only now may anything there be removed) and runs to t_end; a run
   that cannot go on is reported and saved, and *failed set (main exits 3). */
PETSC_EXTERN PetscErrorCode CsphSimRun(CsphSim *sim, PetscBool *failed);
PETSC_EXTERN PetscErrorCode CsphSimDestroy(CsphSim **sim);
/* Decomposition, migration to the owners and a new halo (after set-up and after every step) */
PETSC_EXTERN PetscErrorCode CsphSimRedistribute(CsphSim *sim);

/* The derivation context of this run */
static inline void CsphSimDeriveCtx(const CsphSim *sim, CsphDeriveCtx *c)
{
  CsphPhysicsDeriveCtx(&sim->ph, &sim->P.layout, c);
}

#ifdef __cplusplus
}
#endif
#endif
