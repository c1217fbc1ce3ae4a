/* Time integration with PETSc TS. The swarm's state field is the TS solution vector; because
   DMSwarmMigrate resizes the swarm, each step is one TSSolve on the checked-out field followed
   by TSReset, migration and a new halo (docs/petsc-notes.md). The CFL limit caps every step: it is
   the step of fixed-step methods and the upper step limit of adaptive ones.

   Every state that ends a step is checked (admissible, and its CFL step above -csph_dt_min)
   before it becomes the "last good state"; an inadmissible stage state inside a step is
   reported to TS through TSSetFunctionDomainError (an adaptive TS then retries with half the
   step). A run that cannot go on writes the state that failed as a final snapshot, the last
   good state as a checkpoint, and exits 3. */
#ifndef CSPH_INTEGRATOR_H
#define CSPH_INTEGRATOR_H
#include <petscts.h>
#include <csph/rhs.h>
#include <csph/output.h>
#ifdef __cplusplus
extern "C" {
#endif

/* What the check of a state found */
typedef enum { CSPH_CHECK_OK = 0, CSPH_CHECK_BAD, CSPH_CHECK_DT } CsphCheck;

typedef struct {
  MPI_Comm       comm;
  TS             ts;
  PetscBool      fixed; /* TSADAPTNONE: the CFL step */
  PetscReal      t_end, cfl, dt_min, progress_dt;
  PetscInt       max_retries; /* -csph_step_retries: a failed step is redone with half the step this often */
  PetscInt       retries;     /* steps redone in this run segment */
  PetscReal      atol, rtol;  /* of -ts_atol / -ts_rtol, scaled per state block */
  CsphScales     scales;
  CsphLoop       loop;
  PetscReal     *good; /* the last good state: checked, start of the current step */
  PetscInt       good_cap;
  CsphView       view;         /* the step check's own derived fields */
  PetscInt       nview;        /* of this many particles */
  PetscReal      dt_cfl, hmax; /* from the last check */
  CsphCheck      check;        /* of the last checked state */
  CsphFailure    fail;         /* which particle, when check != CSPH_CHECK_OK */
  PetscBool      restarted;
  PetscLogDouble wall0, wall;
  PetscInt       step0; /* where this run segment began (after a restart) */
  PetscReal      t0;
  PetscLogEvent  ev_decomp, ev_migrate;
} CsphIntegrator;

/* -csph_t_end, -csph_cfl, -csph_dt_min, -csph_progress and the TS (-ts_*); only explicit TS types */
PETSC_EXTERN PetscErrorCode CsphIntegratorSetFromOptions(MPI_Comm comm, CsphRHS *rhs, CsphIntegrator *ti);
PETSC_EXTERN PetscErrorCode CsphIntegratorDestroy(CsphIntegrator *ti);
/* The TS for one step on the checked-out state X (a fresh DM of its size; block tolerances) */
PETSC_EXTERN PetscErrorCode CsphIntegratorStepSetUp(CsphIntegrator *ti, const CsphStateLayout *L, CsphRHS *rhs, Vec X);
/* Checks the n owned state rows X (admissible; CFL step; largest h): sets ti->check, and
   ti->fail for a bad particle or a step below -csph_dt_min. The constants are those of the
   swarm (same order as X). */
PETSC_EXTERN PetscErrorCode CsphStepCheck(CsphIntegrator *ti, const CsphDeriveCtx *dctx, const CsphDomain *dom,
                                          PetscInt n, const PetscReal *X, const CsphConstants *k, PetscReal t);

#ifdef __cplusplus
}
#endif
#endif
