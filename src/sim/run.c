/* The time loop (include/csph/integrator.h): one TSSolve per step on the swarm's state field,
   the check of the state that ends it, output, decomposition and halo. */
#include <csph/sim.h>

static PetscErrorCode Progress(CsphSim *sim, PetscLogDouble *last, PetscReal dt, PetscBool force)
{
  const CsphIntegrator *ti = &sim->ti;
  PetscLogDouble        now;

  PetscFunctionBegin;
  PetscCall(PetscTime(&now));
  if (!force && (ti->progress_dt <= 0 || now - *last < ti->progress_dt)) PetscFunctionReturn(0);
  *last = now;
  {
    const PetscReal      t  = ti->loop.t;
    const PetscLogDouble el = now - ti->wall0, eta = t > ti->t0 ? el * (ti->t_end - t) / (t - ti->t0) : 0;
    PetscCall(PetscPrintf(sim->comm,
                          "csph: step %6" PetscInt_FMT "  t = %.5e  dt = %.3e  wall = %.1f s  ETA = %.1f s\n",
                          ti->loop.step, (double)t, (double)dt, el, eta));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Diagnostics(CsphSim *sim, PetscReal dt)
{
  PetscLogDouble now;

  PetscFunctionBegin;
  PetscCall(PetscTime(&now));
  PetscCall(CsphOutputDiagnostics(&sim->out, &sim->P, sim->ti.loop.t, dt, sim->ti.loop.step, now - sim->ti.wall0));
  PetscFunctionReturn(0);
}

/* A gauge reading from the records the last step check derived (owned particles, before any migration) */
static PetscErrorCode Gauges(CsphSim *sim)
{
  PetscFunctionBegin;
  PetscCall(
    CsphGaugesRecord(&sim->out.gauges, sim->comm, &sim->ph.kernel, sim->ti.nview, sim->ti.view.rec, sim->ti.loop.t));
  PetscFunctionReturn(0);
}

/* A snapshot of the state rows (NULL: the swarm's), with the density of the particles' own volume */
static PetscErrorCode Snapshot(CsphSim *sim, const PetscReal *rows, PetscReal t, PetscInt step)
{
  CsphDeriveCtx  dctx;
  PetscInt       n;
  PetscReal     *rho, *st = NULL;
  PetscBool     *interior;
  CsphOwnDensity own;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(sim->P.sw, &n));
  PetscCall(PetscMalloc2(n + 1, &rho, n + 1, &interior));
  if (!rows) PetscCall(DMSwarmGetField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  PetscCall(CsphRHSOwnDensity(&sim->rhs, rows ? rows : st, rho, interior));
  if (!rows) PetscCall(DMSwarmRestoreField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  own.rho      = rho;
  own.interior = interior;
  CsphSimDeriveCtx(sim, &dctx);
  PetscCall(CsphOutputSnapshotRows(&sim->out, &sim->P, rows, &dctx, &own, t, step));
  PetscCall(PetscFree2(rho, interior));
  PetscFunctionReturn(0);
}

static PetscErrorCode Finish(CsphSim *sim, const char *status, PetscReal t)
{
  CsphIntegrator *ti = &sim->ti;
  CsphRunSummary  s;
  PetscLogDouble  now;

  PetscFunctionBegin;
  PetscCall(PetscTime(&now));
  ti->wall        = now - ti->wall0;
  s.status        = status;
  s.geometry      = sim->ph.geom->name;
  s.scheme        = sim->ph.pair->name;
  s.kernel        = sim->ph.kernel.name;
  s.balance       = CsphBalanceNames[sim->part.balance];
  s.particles     = sim->P.nglobal;
  s.steps         = ti->loop.step;
  s.steps_segment = ti->loop.step - ti->step0;
  s.t             = t;
  s.wall          = ti->wall;
  s.imbalance0    = sim->part.imbalance0;
  s.imbalance     = sim->part.imbalance;
  s.imbalance_max = sim->part.imbalance_max;
  s.repartitions  = sim->part.repartitions;
  s.retries       = ti->retries;
  PetscCall(CsphOutputFinish(&sim->out, &s));
  PetscFunctionReturn(0);
}

/* A run that cannot go on: one message naming the particle, a checkpoint of the last good state
   (the swarm holds it; `good` is where the loop stood), then a final snapshot of the state that
   failed (rows, NULL: the swarm's; it appears in the XDMF series, and a restart from the
   checkpoint drops it), run.json marked failed; collective. */
static PetscErrorCode Failure(CsphSim *sim, const CsphFailure *f, const PetscReal *rows, const CsphLoop *good,
                              PetscBool have_good)
{
  char where[256] = "", status[160];

  PetscFunctionBegin;
  if (f->id >= 0)
    PetscCall(PetscSNPrintf(
      where, sizeof(where),
      ": particle id %" PetscInt_FMT " at (%.6g, %.6g%s), rho = %.6g, e = %.6g, P = %.6g, U = (%.6g, %.6g%s)", f->id,
      (double)f->x[0], (double)f->x[1], CSPH_DIM == 3 ? ", ..." : "", (double)f->rho, (double)f->e, (double)f->P,
      (double)f->u[0], (double)f->u[1], CSPH_DIM == 3 ? ", ..." : ""));
  if (sim->rank == 0)
    fprintf(stderr,
            "csph: run failed at t = %.9g (step %" PetscInt_FMT "): %s%s; final snapshot %s/snap_%04" PetscInt_FMT
            ".h5, %s%s%s (t = %.9g)\n",
            (double)f->t, good->step + 1, f->what, where, sim->out.outdir, sim->out.snap,
            have_good ? "last good state in " : "no checkpoint (the initial state is not admissible)",
            have_good ? sim->out.outdir : "", have_good ? "/checkpoint.h5" : "", (double)good->t);
  if (have_good) PetscCall(CsphCheckpointWrite(&sim->out, &sim->P, good));
  PetscCall(Snapshot(sim, rows, f->t, good->step + 1));
  PetscCall(PetscSNPrintf(status, sizeof(status), "failed: %s", f->what));
  sim->ti.loop = *good;
  PetscCall(Finish(sim, status, good->t));
  PetscFunctionReturn(0);
}

/* One step from the last good state, retried with half the step by adaptive TS types; returns
   whether it succeeded. On failure the swarm holds the last good state again and the state
   that failed is in *rows (allocated), the failure in *f. */
static PetscErrorCode Step(CsphSim *sim, Vec X, PetscInt n, PetscBool *ok, CsphFailure *f, PetscReal **rows)
{
  CsphIntegrator *ti   = &sim->ti;
  CsphLoop       *L    = &ti->loop;
  CsphRHS        *rhs  = &sim->rhs;
  const CsphLoop  good = *L;
  const PetscInt  bs   = sim->P.layout.bs;
  PetscReal       dt   = (ti->fixed || L->dt_next <= 0) ? ti->dt_cfl : PetscMin(L->dt_next, ti->dt_cfl), *x;
  CsphDeriveCtx   dctx;

  PetscFunctionBegin;
  CsphSimDeriveCtx(sim, &dctx);
  *ok = PETSC_FALSE;
  for (int attempt = 0;; attempt++) {
    TSConvergedReason reason;
    const PetscReal  *xr;

    rhs->fail.set = PETSC_FALSE;
    PetscCall(TSSetTime(ti->ts, L->t));
    PetscCall(TSSetTimeStep(ti->ts, dt));
    PetscCall(TSSetMaxTime(ti->ts, PetscMin(L->t_out, ti->t_end)));
    PetscCall(TSSetStepNumber(ti->ts, L->step));
    PetscCall(TSSetMaxSteps(ti->ts, L->step + 1));
    PetscCall(TSRestartStep(ti->ts));
    PetscCall(TSSolve(ti->ts, X));
    PetscCall(TSGetConvergedReason(ti->ts, &reason));
    if (!rhs->fail.set && reason >= 0) {
      CsphConstants   k;
      const PetscReal t0 = L->t;
      PetscCall(VecGetArray(X, &x));
      CsphStateDualSync(&sim->P.layout, n, x);
      PetscCall(VecRestoreArray(X, &x));
      PetscCall(TSGetTime(ti->ts, &L->t));
      PetscCall(TSGetStepNumber(ti->ts, &L->step));
      PetscCall(TSGetTimeStep(ti->ts, &L->dt_next));
      PetscCall(CsphParticlesGetConstants(&sim->P, &k));
      PetscCall(VecGetArrayRead(X, &xr));
      PetscCall(CsphStepCheck(ti, &dctx, &sim->dom, n, xr, &k, L->t));
      PetscCall(VecRestoreArrayRead(X, &xr));
      /* the compaction history and the plastic return, from the state the check derived (the
         deviator enters neither rho, e nor c, and rho_max only grows to the rho the check saw, so
         its verdict holds for the updated state) */
      if (ti->check != CSPH_CHECK_BAD) {
        PetscCall(VecGetArray(X, &x));
        PetscCall(CsphMaterialsAfterStep(&sim->ph.mats, &sim->P.layout, n, x, k.mat, &ti->view, L->t - t0));
        PetscCall(VecRestoreArray(X, &x));
      }
      PetscCall(CsphParticlesRestoreConstants(&sim->P, &k));
      /* an admissible state whose CFL step is too small ends this step and fails the next */
      if (ti->check != CSPH_CHECK_BAD) {
        *ok = PETSC_TRUE;
        PetscFunctionReturn(0);
      }
    }
    PetscCall(VecGetArray(X, &x));
    /* again from the last good state with half the step: a particle a step throws off a wall or the axis
       (its image's push growing as 1/distance) takes the step's whole velocity change before the CFL
       limit, which sees only its speed, can follow (the sand tube's jet head at the top wall) */
    if (attempt < ti->max_retries && 0.5 * dt >= ti->dt_min) {
      *L = good;
      dt *= 0.5;
      ti->retries++;
      PetscCall(PetscInfo(ti->ts, "csph: step %" PetscInt_FMT " retried with dt = %g\n", good.step, (double)dt));
      PetscCall(PetscArraycpy(x, ti->good, (size_t)n * bs));
      PetscCall(VecRestoreArray(X, &x));
      continue;
    }
    /* the stage an RHS rejected, the end state the check rejected, or TS gave up */
    PetscCall(PetscMalloc1((size_t)n * bs + 1, rows));
    if (rhs->fail.set) {
      *f = rhs->fail;
      PetscCall(PetscArraycpy(*rows, rhs->st, (size_t)n * bs));
    } else {
      if (ti->check == CSPH_CHECK_BAD) *f = ti->fail;
      else {
        PetscCall(PetscMemzero(f, sizeof(*f)));
        f->id = -1;
        f->t  = good.t;
        PetscCall(PetscStrncpy(f->what, "the TS step failed", sizeof(f->what)));
      }
      PetscCall(PetscArraycpy(*rows, x, (size_t)n * bs));
    }
    PetscCall(PetscArraycpy(x, ti->good, (size_t)n * bs));
    PetscCall(VecRestoreArray(X, &x));
    *L = good;
    PetscFunctionReturn(0);
  }
}

/* After a step: diagnostics, snapshot, checkpoint, progress, decomposition and halo. */
static PetscErrorCode AfterStep(CsphSim *sim, PetscReal t0, PetscLogDouble *last)
{
  CsphIntegrator *ti  = &sim->ti;
  CsphLoop       *L   = &ti->loop;
  const PetscReal eps = 1e-12 * ti->t_end;

  PetscFunctionBegin;
  PetscCall(Gauges(sim));
  PetscCall(Diagnostics(sim, L->t - t0));
  if (L->t >= L->t_out - eps || L->t >= ti->t_end - eps) {
    PetscCall(Snapshot(sim, NULL, L->t, L->step));
    if (sim->out.gauges.csv) fflush(sim->out.gauges.csv);
    while (L->t_out <= L->t + eps) L->t_out += sim->out.output_dt; /* not clipped to t_end: a restart may go further */
  }
  if (sim->out.checkpoint_dt > 0 && L->t >= L->t_ck - eps) {
    L->t_ck += sim->out.checkpoint_dt;
    PetscCall(CsphCheckpointWrite(&sim->out, &sim->P, L));
  }
  PetscCall(Progress(sim, last, L->t - t0, PETSC_FALSE));
  sim->part.step = L->step;
  PetscCall(CsphSimRedistribute(sim));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimRun(CsphSim *sim, PetscBool *failed)
{
  CsphIntegrator *ti = &sim->ti;
  CsphLoop       *L  = &ti->loop;
  PetscLogDouble  last;
  const PetscReal eps = 1e-12 * ti->t_end;
  const PetscInt  bs  = sim->P.layout.bs;

  PetscFunctionBegin;
  *failed = PETSC_FALSE;
  PetscCall(CsphOutputPrepare(&sim->out, ti->restarted, L));
  PetscCall(PetscTime(&ti->wall0));
  last      = ti->wall0;
  ti->step0 = L->step;
  ti->t0    = L->t;
  PetscCall(PetscLogStagePush(sim->st_run));
  PetscCall(Gauges(sim));
  if (!ti->restarted) {
    PetscCall(Snapshot(sim, NULL, L->t, L->step));
    PetscCall(Diagnostics(sim, 0.0));
  }
  while (L->t < ti->t_end - eps) {
    const CsphLoop  good = *L;
    const PetscReal t0   = L->t;
    PetscReal      *x, *rows = NULL;
    PetscInt        n;
    Vec             X;
    PetscBool       ok;
    CsphFailure     f;

    if (ti->check != CSPH_CHECK_OK) { /* the state that ended the last step (or the initial one) cannot go on */
      PetscCall(Failure(sim, &ti->fail, NULL, &good, (PetscBool)(ti->check == CSPH_CHECK_DT)));
      *failed = PETSC_TRUE;
      break;
    }
    PetscCall(DMSwarmGetLocalSize(sim->P.sw, &n));
    if (n * bs > ti->good_cap) {
      PetscCall(PetscFree(ti->good));
      ti->good_cap = (n + n / 8 + 64) * bs;
      PetscCall(PetscMalloc1(ti->good_cap, &ti->good));
    }
    PetscCall(DMSwarmCreateGlobalVectorFromField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, &X));
    PetscCall(VecGetArray(X, &x));
    PetscCall(PetscArraycpy(ti->good, x, (size_t)n * bs));
    PetscCall(VecRestoreArray(X, &x));
    PetscCall(CsphIntegratorStepSetUp(ti, &sim->P.layout, &sim->rhs, X));
    sim->rhs.x0 = ti->good;
    PetscCall(Step(sim, X, n, &ok, &f, &rows));
    PetscCall(TSReset(ti->ts));
    PetscCall(DMSwarmDestroyGlobalVectorFromField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, &X));
    if (!ok) {
      PetscCall(Failure(sim, &f, rows, &good, PETSC_TRUE));
      PetscCall(PetscFree(rows));
      *failed = PETSC_TRUE;
      break;
    }
    PetscCall(AfterStep(sim, t0, &last));
  }
  if (!*failed) {
    if (ti->progress_dt > 0) PetscCall(Progress(sim, &last, L->dt_next, PETSC_TRUE));
    PetscCall(Finish(sim, "finished", L->t));
  }
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(0);
}
