/* Time integration with PETSc TS. The swarm's state field is the TS solution vector; because
   DMSwarmMigrate resizes the swarm, each step is one TSSolve on the checked-out field followed
   by TSReset, migration and a new halo (petsc-notes.md). The CFL limit caps every step: it is
   the step of fixed-step methods and the upper step limit of adaptive ones (TSAdaptSetStepLimits). */
#include <csph/sim.h>
#include <petscdmshell.h>

/* The TS and its options (-ts_*); the state vector comes per step. */
PetscErrorCode CsphTSCreate(CsphSim *sim)
{
  TSAdapt adapt;

  PetscFunctionBegin;
  PetscCall(TSCreate(sim->comm, &sim->ts));
  PetscCall(TSSetProblemType(sim->ts, TS_NONLINEAR));
  PetscCall(TSSetRHSFunction(sim->ts, NULL, CsphRHS, sim));
  /* default: two-stage SSP Runge-Kutta (Heun), CFL-limited fixed steps */
  PetscCall(TSSetType(sim->ts, TSSSP));
  PetscCall(TSSSPSetType(sim->ts, TSSSPRKS2));
  PetscCall(TSSSPSetNumStages(sim->ts, 2));
  PetscCall(TSGetAdapt(sim->ts, &adapt));
  PetscCall(TSAdaptSetType(adapt, TSADAPTNONE));
  PetscCall(TSSetMaxTime(sim->ts, sim->t_end));
  PetscCall(TSSetExactFinalTime(sim->ts, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetFromOptions(sim->ts));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimSetUp(CsphSim *sim)
{
  PetscFunctionBegin;
  PetscCall(PetscLogStagePush(sim->st_setup));
  PetscCall(CsphParticlesCreate(sim->comm, &sim->sw));
  if (sim->restart[0]) PetscCall(CsphCheckpointRead(sim));
  else {
    PetscCall(CsphSceneGenerate(sim));
    sim->loop.t     = 0;
    sim->loop.step  = 0;
    sim->loop.t_out = sim->output_dt;
    sim->loop.t_ck  = sim->checkpoint_dt;
  }
  PetscCall(CsphDecompose(sim));
  PetscCall(CsphHaloBuild(sim));
  sim->halo.imbalance0 = sim->halo.imbalance;
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(0);
}

static PetscErrorCode Progress(CsphSim *sim, PetscInt step, PetscReal t, PetscReal dt, PetscLogDouble *last, PetscBool force)
{
  PetscLogDouble now;

  PetscFunctionBegin;
  PetscCall(PetscTime(&now));
  if (!force && (sim->progress_dt <= 0 || now - *last < sim->progress_dt)) PetscFunctionReturn(0);
  *last = now;
  {
    PetscLogDouble el = now - sim->wall0, eta = t > sim->t0 ? el * (sim->t_end - t) / (t - sim->t0) : 0;
    PetscCall(PetscPrintf(sim->comm, "csph: step %6" PetscInt_FMT "  t = %.5e  dt = %.3e  wall = %.1f s  ETA = %.1f s\n", step, (double)t, (double)dt, el, eta));
  }
  PetscFunctionReturn(0);
}

/* A non-finite state after the last stage (no RHS saw it): flag the lowest-id particle. */
static PetscErrorCode CheckFinite(CsphSim *sim, const PetscReal *X, PetscReal t)
{
  PetscFunctionBegin;
  sim->fail.local = PETSC_FALSE;
  for (PetscInt i = 0; i < sim->w.nown; i++) {
    PetscBool bad = PETSC_FALSE;
    for (int c = 0; c < CSPH_NSTATE; c++) bad = (PetscBool)(bad || PetscIsInfOrNanReal(X[i * CSPH_NSTATE + c]));
    if (bad && (!sim->fail.local || sim->w.id[i] < sim->w.id[sim->fail.lid])) { sim->fail.local = PETSC_TRUE; sim->fail.lid = i; }
  }
  if (sim->fail.local) PetscCall(PetscArraycpy(sim->w.st, X, (size_t)sim->w.nown * CSPH_NSTATE));
  PetscCall(CsphFailureCheck(sim, t, "non-finite state after the step"));
  PetscFunctionReturn(0);
}

/* A failed run: one message naming the particle, a final snapshot of the state that failed
   (for ParaView), a checkpoint of the last good state, run.json marked failed; collective. */
static PetscErrorCode Failure(CsphSim *sim, const CsphLoop *good)
{
  const CsphFailure *f = &sim->fail;
  PetscReal         *st;
  PetscInt           n;

  PetscFunctionBegin;
  if (sim->rank == 0)
    fprintf(stderr, "csph: run failed at t = %.9g (step %" PetscInt_FMT "): %s: particle id %" PetscInt_FMT " at (%.6g, %.6g), rho = %.6g, e = %.6g, P = %.6g, U = (%.6g, %.6g); final snapshot %s/snap_%04" PetscInt_FMT ".h5, last good state in %s/checkpoint.h5 (t = %.9g)\n",
            (double)f->t, good->step + 1, f->what, f->id, (double)f->x[0], (double)f->x[1], (double)f->rho, (double)f->e, (double)f->P, (double)f->u[0], (double)f->u[1], sim->outdir, sim->snap, sim->outdir, (double)good->t);
  PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(PetscArraycpy(st, sim->w.st, (size_t)n * CSPH_NSTATE));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(CsphOutputSnapshot(sim, f->t, good->step + 1));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(PetscArraycpy(st, sim->good, (size_t)n * CSPH_NSTATE));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  sim->loop = *good;
  PetscCall(CsphCheckpointWrite(sim, "checkpoint.h5"));
  PetscCall(CsphOutputFinish(sim, good->t));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimRun(CsphSim *sim)
{
  CsphLoop      *L = &sim->loop;
  PetscLogDouble last;
  TSAdapt        adapt;
  PetscBool      fixed;
  const PetscReal eps = 1e-12 * sim->t_end;

  PetscFunctionBegin;
  PetscCall(PetscTime(&sim->wall0));
  last       = sim->wall0;
  sim->step0 = L->step;
  sim->t0    = L->t;
  PetscCall(PetscLogStagePush(sim->st_run));
  if (!sim->restarted) {
    PetscCall(CsphOutputSnapshot(sim, L->t, L->step));
    PetscCall(CsphOutputDiagnostics(sim, L->t, 0.0, L->step));
  }
  PetscCall(TSGetAdapt(sim->ts, &adapt));
  PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &fixed));
  while (L->t < sim->t_end - eps) {
    const PetscScalar *x;
    PetscReal          dt, t0 = L->t;

    const CsphLoop     good = *L;
    PetscErrorCode     ierr;
    PetscInt           n;

    PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
    if (n * CSPH_NSTATE > sim->good_cap) {
      PetscCall(PetscFree(sim->good));
      sim->good_cap = (n + n / 8 + 64) * CSPH_NSTATE;
      PetscCall(PetscMalloc1(sim->good_cap, &sim->good));
    }
    PetscCall(DMSwarmCreateGlobalVectorFromField(sim->sw, CSPH_FIELD_STATE, &sim->X));
    PetscCall(VecGetArrayRead(sim->X, &x));
    PetscCall(PetscArraycpy(sim->good, x, (size_t)n * CSPH_NSTATE));
    ierr = CsphComputeDt(sim, x, &sim->dt_cfl);
    PetscCall(VecRestoreArrayRead(sim->X, &x));
    if (ierr == CSPH_ERR_FAIL) {
      PetscCall(DMSwarmDestroyGlobalVectorFromField(sim->sw, CSPH_FIELD_STATE, &sim->X));
      PetscCall(Failure(sim, &good));
      PetscFunctionReturn(CSPH_ERR_FAIL);
    }
    PetscCall(ierr);
    dt = (fixed || L->dt_next <= 0) ? sim->dt_cfl : PetscMin(L->dt_next, sim->dt_cfl);
    if (!fixed) PetscCall(TSAdaptSetStepLimits(adapt, sim->dt_min, sim->dt_cfl));
    {
      /* a fresh DMShell per step: work vectors that TS and TSAdapt take from the DM then have
         the size of the migrated swarm */
      DM shell;
      PetscCall(DMShellCreate(sim->comm, &shell));
      PetscCall(DMShellSetGlobalVector(shell, sim->X));
      PetscCall(TSSetDM(sim->ts, shell));
      PetscCall(DMDestroy(&shell));
      PetscCall(TSSetRHSFunction(sim->ts, NULL, CsphRHS, sim));
    }
    PetscCall(TSSetTime(sim->ts, L->t));
    PetscCall(TSSetTimeStep(sim->ts, dt));
    PetscCall(TSSetMaxTime(sim->ts, PetscMin(L->t_out, sim->t_end)));
    PetscCall(TSSetStepNumber(sim->ts, L->step));
    PetscCall(TSSetMaxSteps(sim->ts, L->step + 1));
    PetscCall(TSRestartStep(sim->ts));
    ierr = TSSolve(sim->ts, sim->X);
    TSConvergedReason reason = TS_CONVERGED_ITERATING;
    if (ierr == 0) PetscCall(TSGetConvergedReason(sim->ts, &reason));
    if (ierr == CSPH_ERR_FAIL || reason < 0) {
      if (!sim->fail.set) { /* TS gave up (e.g. an adaptive step collapsed) */
        sim->fail.local = PETSC_FALSE;
        PetscCall(CsphFailureCheck(sim, L->t, "TS step failed"));
        sim->fail.set = PETSC_TRUE;
        sim->fail.t   = L->t;
        PetscCall(PetscStrncpy(sim->fail.what, "the TS step failed", sizeof(sim->fail.what)));
      }
      PetscCall(TSReset(sim->ts));
      PetscCall(DMSwarmDestroyGlobalVectorFromField(sim->sw, CSPH_FIELD_STATE, &sim->X));
      PetscCall(Failure(sim, &good));
      PetscFunctionReturn(CSPH_ERR_FAIL);
    }
    PetscCall(ierr);
    PetscCall(TSGetTime(sim->ts, &L->t));
    PetscCall(TSGetStepNumber(sim->ts, &L->step));
    PetscCall(TSGetTimeStep(sim->ts, &L->dt_next));
    PetscCall(VecGetArrayRead(sim->X, &x));
    PetscCall(CheckFinite(sim, x, L->t));
    PetscCall(VecRestoreArrayRead(sim->X, &x));
    PetscCall(TSReset(sim->ts));
    PetscCall(DMSwarmDestroyGlobalVectorFromField(sim->sw, CSPH_FIELD_STATE, &sim->X));
    if (sim->fail.set) {
      PetscCall(Failure(sim, &good));
      PetscFunctionReturn(CSPH_ERR_FAIL);
    }
    sim->steps = L->step;

    PetscCall(CsphOutputDiagnostics(sim, L->t, L->t - t0, L->step));
    if (L->t >= L->t_out - eps || L->t >= sim->t_end - eps) {
      PetscCall(CsphOutputSnapshot(sim, L->t, L->step));
      while (L->t_out <= L->t + eps) L->t_out += sim->output_dt; /* not clipped to t_end: a restart may go further */
    }
    if (sim->checkpoint_dt > 0 && L->t >= L->t_ck - eps) {
      L->t_ck += sim->checkpoint_dt;
      PetscCall(CsphCheckpointWrite(sim, "checkpoint.h5"));
    }
    PetscCall(Progress(sim, L->step, L->t, L->t - t0, &last, PETSC_FALSE));
    PetscCall(CsphDecompose(sim));
    PetscCall(CsphHaloBuild(sim));
  }
  if (sim->progress_dt > 0) PetscCall(Progress(sim, L->step, L->t, L->dt_next, &last, PETSC_TRUE));
  PetscCall(CsphOutputFinish(sim, L->t));
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(0);
}
