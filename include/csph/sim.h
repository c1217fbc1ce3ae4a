/* The simulation object: configuration, particles, TS, halo, work arrays and output.
   One per run; main.c only creates it, runs it and destroys it. */
#ifndef CSPH_SIM_H
#define CSPH_SIM_H
#include <petscts.h>
#include <petscsf.h>
#include <csph/kernel.h>
#include <csph/riemann.h>
#include <csph/eos.h>
#include <csph/scheme.h>
#include <csph/particles.h>
#include <csph/neighbours.h>
#include <csph/boundary.h>
#include <csph/scene.h>
#include <csph/reconstruct.h>
#ifdef __cplusplus
extern "C" {
#endif

/* Halo: ghost copies of other ranks' (and periodic images of own) particles within reach. */
typedef struct {
  PetscSF      sf;     /* roots: owned particles; leaves: halo slots */
  PetscInt     nleaf;
  PetscReal   *shift;  /* nleaf x 2 periodic shift added on arrival */
  PetscInt    *scode;  /* per leaf: CsphImageCode of the shift */
  MPI_Datatype state_type, grad_type;
  /* coarse cells that carry the decomposition */
  PetscReal    lo[2], size[2];
  PetscInt     nc[2];
  PetscInt    *owner;  /* coarse cell -> rank */
  PetscInt     ncap;
  PetscReal    reach;  /* coarse cell side lower bound */
  PetscReal    hmax;   /* largest smoothing length at the last decomposition */
  PetscBool    grid_valid;
  /* load balancing */
  PetscInt     balance;          /* CsphBalanceType */
  PetscReal    balance_threshold; /* repartition when max/mean load exceeds this */
  PetscReal    imbalance;        /* max/mean particles per rank after the last decomposition */
  PetscReal    imbalance_max;    /* largest seen over the run, after balancing */
  PetscReal    imbalance0;       /* after the first decomposition */
  PetscInt     repartitions;
} CsphHalo;

/* Which periodic image (shift counts sx, sy in -3..3) a copy is: part of the sort key that
   orders cells the same way on every rank (CsphAddMirrors). */
static inline PetscInt CsphImageCode(PetscInt sx, PetscInt sy) { return (sx + 3) * 7 + (sy + 3); }

/* What the energy slot of the state holds: E = e + |U|^2/2 (the talk's eqs. 14, 17; total energy
   conserved to round-off by every RK step) or e (same semi-discrete exchange, de = dE - U.dU;
   e cannot go negative through the O(dt^2) kinetic-energy error of E - |U|^2/2). */
typedef enum { CSPH_ENERGY_TOTAL = 0, CSPH_ENERGY_INTERNAL = 1 } CsphEnergyForm;
PETSC_EXTERN const char *CsphEnergyNames[];

typedef enum { CSPH_BALANCE_NONE = 0, CSPH_BALANCE_SLAB = 1, CSPH_BALANCE_METIS = 2 } CsphBalanceType;
PETSC_EXTERN const char *CsphBalanceNames[];

/* Arrays of one RHS evaluation: owned [0, nown), halo [nown, nown + nhalo), mirror ghosts after. */
typedef struct {
  PetscInt      nown, nhalo, nmirror, nall, cap;
  PetscReal    *st;     /* nall x CSPH_NSTATE */
  PetscReal    *mass, *rho0;
  PetscInt     *mat, *id;
  PetscInt64   *key;    /* (64 id + image code) 4 + mirror kind: orders cells the same way on every rank */
  PetscInt     *msrc;   /* per mirror ghost: its source index */
  PetscInt     *mdim;   /* per mirror ghost: the reflected dimension */
  CsphGrad     *gu, *gs; /* gradient-pass results, unsorted and cell-sorted (MUSCL/KGC only) */
  PetscInt      gcap;
  PetscReal    *rho, *e, *P, *c; /* derived for owned + halo */
  CsphPart     *pu, *ps;    /* unsorted and cell-sorted pair records */
  CsphAcc      *acc;        /* accumulators in sorted order */
  PetscInt     *matidx;     /* owned+halo indices grouped by material */
  PetscInt      matstart[CSPH_MAX_MATERIALS + 1];
  CsphCellList  cl;
  PetscReal     hmax;
} CsphWork;

typedef struct {
  PetscReal mass, mom[2], energy;
} CsphTotals;

/* The first (lowest-id) inadmissible particle of a failed run, the same on every rank. */
typedef struct {
  PetscBool local;    /* this rank saw one in the current evaluation */
  PetscInt  lid;      /* its local index */
  PetscBool set;      /* collective: the run has failed */
  PetscInt  id;
  PetscReal t, x[2], u[2], rho, e, P;
  char      what[128];
} CsphFailure;

/* Where the time loop stands; all of it goes into a checkpoint. */
typedef struct {
  PetscReal t, dt_next, t_out, t_ck;
  PetscInt  step;
} CsphLoop;

typedef struct CsphSim {
  MPI_Comm     comm;
  PetscMPIInt  rank, size;
  char         name[PETSC_MAX_PATH_LEN];
  /* physics */
  CsphGeometry geom;
  CsphScheme   scheme;   /* as configured */
  CsphScheme   pair;     /* used by the pair loop (planar overrides) */
  CsphRiemann  riemann;
  CsphKernel   kernel;
  PetscReal    eta, cfl, t_end, dt_min, h_max;
  PetscReal    axis_zone, axis_blend;
  PetscInt     reconstruction, correction; /* CSPH_RECON_*, CSPH_CORR_* */
  CsphLimiter  limiter;
  PetscReal    kgc_eig_min;
  PetscReal    shock_s;
  PetscInt     energy;   /* CsphEnergyForm */
  CsphScene    scene;
  CsphDomain   domain;
  char         reference[PETSC_MAX_PATH_LEN];
  /* particles and integration */
  DM           sw;
  TS           ts;
  Vec          X;  /* checked-out state field during a step */
  PetscInt     nglobal;
  CsphHalo     halo;
  CsphWork     w;
  PetscReal    dt_cfl;
  /* output */
  char         outdir[PETSC_MAX_PATH_LEN];
  PetscInt     nsnap, snap;
  PetscReal    output_dt, progress_dt, checkpoint_dt;
  char         restart[PETSC_MAX_PATH_LEN];
  CsphLoop     loop;
  PetscBool    restarted;
  CsphFailure  fail;
  PetscReal   *good;      /* state at the start of the current step (the last good state) */
  PetscInt     good_cap;
  PetscReal    t_stage;   /* time of the RHS being evaluated */
  FILE        *diag;
  PetscReal   *snap_times;
  PetscInt     snap_cap;
  CsphTotals   tot0, tot_last;
  PetscLogDouble wall;
  double       rss0;  /* resident set size (bytes) when the simulation was created */
  PetscBool    help;
  PetscLogDouble wall0;
  PetscInt     steps, step0; /* step0, t0: where this run segment began (after a restart) */
  PetscReal    t0;
  /* profiling */
  PetscLogEvent ev_grad, ev_rhs, ev_halo, ev_derive, ev_neigh, ev_pairs, ev_migrate, ev_output, ev_decomp;
  PetscLogStage st_setup, st_run, st_output;
} CsphSim;

PETSC_EXTERN PetscErrorCode CsphSimCreate(MPI_Comm comm, CsphSim **sim);
PETSC_EXTERN PetscErrorCode CsphSimSetFromOptions(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphSimSetUp(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphSimRun(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphSimDestroy(CsphSim **sim);

/* pieces (used by the driver and by tests) */
PETSC_EXTERN PetscErrorCode CsphSceneSetFromOptions(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphTSCreate(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphSceneGenerate(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphDomainSetFromOptions(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphRHS(TS ts, PetscReal t, Vec X, Vec F, void *ctx);
PETSC_EXTERN PetscErrorCode CsphRHSLocal(CsphSim *sim, const PetscReal *X, PetscReal *F);
PETSC_EXTERN PetscErrorCode CsphDerive(CsphSim *sim, PetscInt n);
PETSC_EXTERN PetscErrorCode CsphAddMirrors(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphPairLoop(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphSortParticles(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphGradients(CsphSim *sim);
PETSC_EXTERN void           CsphSources(const CsphSim *sim, PetscReal *F);
PETSC_EXTERN PetscErrorCode CsphFailureCheck(CsphSim *sim, PetscReal t, const char *what);
PETSC_EXTERN PetscErrorCode CsphComputeDt(CsphSim *sim, const PetscReal *X, PetscReal *dt);
PETSC_EXTERN PetscErrorCode CsphTotalsCompute(CsphSim *sim, const PetscReal *X, CsphTotals *t);
PETSC_EXTERN PetscErrorCode CsphDecompose(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphHaloBuild(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphHaloState(CsphSim *sim, const PetscReal *X);
PETSC_EXTERN PetscErrorCode CsphHaloConstants(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphHaloDestroy(CsphHalo *h);
PETSC_EXTERN PetscErrorCode CsphWorkReserve(CsphWork *w, PetscInt n);
PETSC_EXTERN PetscErrorCode CsphWorkDestroy(CsphWork *w);
PETSC_EXTERN PetscErrorCode CsphOutputPrepare(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphOutputSnapshot(CsphSim *sim, PetscReal t, PetscInt step);
PETSC_EXTERN PetscErrorCode CsphOutputDiagnostics(CsphSim *sim, PetscReal t, PetscReal dt, PetscInt step);
PETSC_EXTERN PetscErrorCode CsphOutputFinish(CsphSim *sim, PetscReal t);
PETSC_EXTERN PetscErrorCode CsphErrorHandlerPush(void);
PETSC_EXTERN PetscErrorCode CsphCheckpointWrite(CsphSim *sim, const char *name);
PETSC_EXTERN PetscErrorCode CsphCheckpointRead(CsphSim *sim);
PETSC_EXTERN PetscErrorCode CsphOptionsChoice(PetscOptionItems *PetscOptionsObject, MPI_Comm comm, const char *opt, const char *help, const char *const *names, PetscInt *value, PetscBool *set);
#define CsphChoice(comm, opt, help, names, value, set) CsphOptionsChoice(PetscOptionsObject, comm, opt, help, names, value, set)

/* One-line user errors: the handler prints "csph: error: <msg>" once and the run exits 2. */
#define CSPH_ERR_INPUT PETSC_ERR_USER_INPUT
/* A failed run (inadmissible state, time step below the floor): reported once, exit 3. */
#define CSPH_ERR_FAIL 1001 /* outside PETSc's codes: no PETSc error is mistaken for it */
#define CsphInputError(comm, ...) SETERRQ(comm, CSPH_ERR_INPUT, __VA_ARGS__)
/* Option checks are skipped under -help, so every option is listed even without a case. */
#define CsphRequire(sim, cond, ...) \
  do { \
    if (!(cond) && !(sim)->help) CsphInputError((sim)->comm, __VA_ARGS__); \
  } while (0)

#ifdef __cplusplus
}
#endif
#endif
