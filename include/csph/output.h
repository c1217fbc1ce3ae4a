/* Output: one HDF5 file per snapshot (written collectively, rows ordered by particle id so the
   files do not depend on the rank count) with every CSPH_FIELD_F_SNAPSHOT field of the table,
   an XDMF time series for ParaView's XDMF reader, a per-step diagnostics table, run.json with
   the run's figures, and checkpoints (every CSPH_FIELD_F_CHECKPOINT field and where the time
   loop stands). Files are written under a temporary name and renamed, so a crash never leaves a
   half-written one behind. */
#ifndef CSPH_OUTPUT_H
#define CSPH_OUTPUT_H
#include <csph/derive.h>
#include <csph/gauges.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  PetscReal mass, mom[CSPH_DIM], energy;
} CsphTotals;

/* Where the time loop stands; all of it goes into a checkpoint. */
typedef struct {
  PetscReal t, dt_next, t_out, t_ck;
  PetscInt  step;
} CsphLoop;

/* The density of the particles' own volume at a snapshot (CsphRHSOwnDensity) */
typedef struct {
  const PetscReal *rho;      /* per local particle */
  const PetscBool *interior; /* whether its neighbourhood is complete */
} CsphOwnDensity;

typedef struct {
  MPI_Comm      comm;
  PetscMPIInt   rank, nranks;
  char          name[PETSC_MAX_PATH_LEN];
  char          outdir[PETSC_MAX_PATH_LEN];
  char          reference[PETSC_MAX_PATH_LEN];
  char          restart[PETSC_MAX_PATH_LEN];
  char          fingerprint[256]; /* what makes a checkpoint belong to this case */
  PetscInt      nsnap, snap;
  PetscReal     output_dt, checkpoint_dt;
  FILE         *diag;
  PetscReal    *snap_times;
  PetscInt      snap_cap;
  CsphTotals    tot0, tot_last;
  double        rss0;                  /* resident set size (bytes) when the run started */
  CsphView      view;                  /* derived fields of the snapshots */
  PetscReal     derr_worst, derr_time; /* largest |rho/rho_own - 1| of interior particles, when */
  CsphGauges    gauges;
  PetscLogEvent ev;
} CsphOutput;

/* The run's figures for run.json */
typedef struct {
  const char *status; /* "finished" or "failed: ..." */
  const char *geometry, *scheme, *kernel, *balance;
  PetscInt    particles, steps, steps_segment;
  PetscReal   t, wall, imbalance0, imbalance, imbalance_max;
  PetscInt    repartitions;
  PetscInt    retries; /* steps redone with half the step (-csph_step_retries) */
} CsphRunSummary;

/* -csph_name, -csph_output, snapshot and checkpoint options; t_end for the default spacing */
PETSC_EXTERN PetscErrorCode CsphOutputSetFromOptions(MPI_Comm comm, PetscReal t_end, CsphOutput *o);
PETSC_EXTERN PetscErrorCode CsphOutputDestroy(CsphOutput *o);
/* Creates the output folder and checks it is writable; only then removes what an earlier run
   there wrote (after a restart, only what lies past the checkpoint). Called after every option
   has been validated. */
PETSC_EXTERN PetscErrorCode CsphOutputPrepare(CsphOutput *o, PetscBool restarted, const CsphLoop *loop);
PETSC_EXTERN PetscErrorCode CsphOutputSnapshot(CsphOutput *o, CsphParticles *P, const CsphDeriveCtx *dctx,
                                               const CsphOwnDensity *own, PetscReal t, PetscInt step);
/* Snapshot of explicit state rows (a failed state the swarm does not hold) */
PETSC_EXTERN PetscErrorCode CsphOutputSnapshotRows(CsphOutput *o, CsphParticles *P, const PetscReal *rows,
                                                   const CsphDeriveCtx *dctx, const CsphOwnDensity *own, PetscReal t,
                                                   PetscInt step);
PETSC_EXTERN PetscErrorCode CsphOutputDiagnostics(CsphOutput *o, CsphParticles *P, PetscReal t, PetscReal dt,
                                                  PetscInt step, PetscLogDouble wall);
PETSC_EXTERN PetscErrorCode CsphOutputFinish(CsphOutput *o, const CsphRunSummary *s);
PETSC_EXTERN PetscErrorCode CsphTotalsCompute(MPI_Comm comm, const CsphStateLayout *L, PetscInt n, const PetscReal *st,
                                              const PetscReal *mass, CsphTotals *t);

PETSC_EXTERN PetscErrorCode CsphCheckpointWrite(CsphOutput *o, CsphParticles *P, const CsphLoop *loop);
/* Fills the (empty) swarm from o->restart and the loop state; nmat: materials the case declares */
PETSC_EXTERN PetscErrorCode CsphCheckpointRead(CsphOutput *o, CsphParticles *P, PetscInt nmat, CsphLoop *loop);

#ifdef __cplusplus
}
#endif
#endif
