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
  PetscCall(CsphSceneGenerate(sim));
  PetscCall(CsphDecompose(sim));
  PetscCall(CsphHaloBuild(sim));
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
    PetscLogDouble el = now - sim->wall0, eta = t > 0 ? el * (sim->t_end - t) / t : 0;
    PetscCall(PetscPrintf(sim->comm, "csph: step %6" PetscInt_FMT "  t = %.5e  dt = %.3e  wall = %.1f s  ETA = %.1f s\n", step, (double)t, (double)dt, el, eta));
  }
  PetscFunctionReturn(0);
}

/* Stops the run if the state is no longer finite. */
static PetscErrorCode CheckFinite(CsphSim *sim, const PetscReal *X, PetscReal t, PetscInt step)
{
  PetscInt bad = -1;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < sim->w.nown * CSPH_NSTATE && bad < 0; i++)
    if (PetscIsInfOrNanReal(X[i])) bad = i / CSPH_NSTATE;
  {
    PetscInt any = bad >= 0 ? 1 : 0;
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &any, 1, MPIU_INT, MPI_MAX, sim->comm));
    if (any) SETERRQ(sim->comm, PETSC_ERR_FP, "non-finite state at t = %g, step %" PetscInt_FMT " (particle id %" PetscInt_FMT " on rank %d)", (double)t, step, bad >= 0 ? sim->w.id[bad] : -1, bad >= 0 ? sim->rank : -1);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimRun(CsphSim *sim)
{
  PetscReal      t = 0.0, dt_next = 0.0, t_out;
  PetscInt       step = 0;
  PetscLogDouble last;
  TSAdapt        adapt;
  PetscBool      fixed;

  PetscFunctionBegin;
  PetscCall(PetscTime(&sim->wall0));
  last = sim->wall0;
  PetscCall(PetscLogStagePush(sim->st_run));
  PetscCall(CsphOutputSnapshot(sim, t, step));
  PetscCall(CsphOutputDiagnostics(sim, t, 0.0, step));
  PetscCall(TSGetAdapt(sim->ts, &adapt));
  PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &fixed));
  sim->output_dt = sim->t_end / sim->nsnap;
  t_out          = sim->output_dt;
  while (t < sim->t_end * (1 - 1e-12)) {
    const PetscScalar *x;
    PetscReal          dt, t0 = t;

    PetscCall(DMSwarmCreateGlobalVectorFromField(sim->sw, CSPH_FIELD_STATE, &sim->X));
    PetscCall(VecGetArrayRead(sim->X, &x));
    PetscCall(CsphComputeDt(sim, x, &sim->dt_cfl));
    PetscCall(VecRestoreArrayRead(sim->X, &x));
    dt = (fixed || dt_next <= 0) ? sim->dt_cfl : PetscMin(dt_next, sim->dt_cfl);
    if (!fixed) PetscCall(TSAdaptSetStepLimits(adapt, sim->dt_min, sim->dt_cfl));
    if (dt < sim->dt_min) SETERRQ(sim->comm, PETSC_ERR_NOT_CONVERGED, "time step %g below -csph_dt_min %g at t = %g, step %" PetscInt_FMT, (double)dt, (double)sim->dt_min, (double)t, step);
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
    PetscCall(TSSetTime(sim->ts, t));
    PetscCall(TSSetTimeStep(sim->ts, dt));
    PetscCall(TSSetMaxTime(sim->ts, PetscMin(t_out, sim->t_end)));
    PetscCall(TSSetStepNumber(sim->ts, step));
    PetscCall(TSSetMaxSteps(sim->ts, step + 1));
    PetscCall(TSRestartStep(sim->ts));
    PetscCall(TSSolve(sim->ts, sim->X));
    PetscCall(TSGetTime(sim->ts, &t));
    PetscCall(TSGetStepNumber(sim->ts, &step));
    PetscCall(TSGetTimeStep(sim->ts, &dt_next));
    PetscCall(VecGetArrayRead(sim->X, &x));
    PetscCall(CheckFinite(sim, x, t, step));
    PetscCall(VecRestoreArrayRead(sim->X, &x));
    PetscCall(TSReset(sim->ts));
    PetscCall(DMSwarmDestroyGlobalVectorFromField(sim->sw, CSPH_FIELD_STATE, &sim->X));
    sim->steps = step;

    PetscCall(CsphOutputDiagnostics(sim, t, t - t0, step));
    if (t >= t_out * (1 - 1e-12) || t >= sim->t_end * (1 - 1e-12)) {
      PetscCall(CsphOutputSnapshot(sim, t, step));
      t_out = PetscMin(sim->t_end, t_out + sim->output_dt);
    }
    PetscCall(Progress(sim, step, t, t - t0, &last, PETSC_FALSE));
    PetscCall(CsphDecompose(sim));
    PetscCall(CsphHaloBuild(sim));
  }
  if (sim->progress_dt > 0) PetscCall(Progress(sim, step, t, 0.0, &last, PETSC_TRUE));
  PetscCall(CsphOutputFinish(sim, t));
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(0);
}
