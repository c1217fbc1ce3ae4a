/* The TS, its options, and the check of every state that ends a step (include/csph/integrator.h). */
#include <csph/integrator.h>
#include <csph/options.h>
#include <string.h>
#include <petscdmshell.h>

static PetscErrorCode RHSFunction(TS ts, PetscReal t, Vec X, Vec F, void *ctx)
{
  CsphRHS           *rhs = (CsphRHS *)ctx;
  const PetscScalar *x;
  PetscScalar       *f;

  PetscFunctionBegin;
  (void)ts;
  rhs->t = t;
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayWrite(F, &f));
  PetscCall(CsphRHSEvaluate(rhs, x, f));
  PetscCall(VecRestoreArrayWrite(F, &f));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

/* A stage is accepted unless an RHS of this step saw an inadmissible state. An adaptive TS
   retries the step; it is told to halve it (TSRK retries with the step it is given). */
static PetscErrorCode DomainError(TS ts, PetscReal t, Vec Y, PetscBool *accept)
{
  CsphRHS  *rhs;
  TSAdapt   adapt;
  PetscBool none;

  PetscFunctionBegin;
  (void)t;
  (void)Y;
  PetscCall(TSGetApplicationContext(ts, &rhs));
  *accept = (PetscBool)!rhs->fail.set;
  if (*accept) PetscFunctionReturn(0);
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &none));
  if (!none) {
    PetscReal dt;
    PetscCall(TSGetTimeStep(ts, &dt));
    PetscCall(TSSetTimeStep(ts, 0.5 * dt));
    PetscCall(PetscInfo(ts, "csph: inadmissible stage state (%s), step retried with dt = %g\n", rhs->fail.what,
                        (double)(0.5 * dt)));
    rhs->fail.set = PETSC_FALSE;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphIntegratorSetFromOptions(MPI_Comm comm, CsphRHS *rhs, CsphIntegrator *ti)
{
  TSAdapt   adapt;
  PetscBool ok = PETSC_FALSE;
  TSType    type;

  PetscFunctionBegin;
  ti->comm = comm;
  PetscOptionsBegin(comm, NULL, "csph time integration", "csph");
  PetscCall(CsphOptionsReal("-csph_t_end", "Final time", 0.2, &ti->t_end, CSPH_POSITIVE, NULL));
  PetscCall(CsphOptionsReal("-csph_cfl", "CFL number: dt = cfl min h/(c + |U|)", 0.3, &ti->cfl,
                            CSPH_RANGE(0.0, 10.0, PETSC_TRUE, PETSC_FALSE), NULL));
  PetscCall(CsphOptionsReal("-csph_dt_min",
                            "Smallest time step before the run is stopped as failed (default 1e-12 t_end)",
                            1e-12 * ti->t_end, &ti->dt_min, CSPH_RANGE(0.0, ti->t_end, PETSC_TRUE, PETSC_FALSE), NULL));
  PetscCall(CsphOptionsReal("-csph_progress", "Wall seconds between progress lines (0: none)", 5.0, &ti->progress_dt,
                            CSPH_NONNEGATIVE, NULL));
  PetscCall(CsphOptionsInt("-csph_step_retries",
                           "A step that ends in an inadmissible state (or an adaptive TS rejects) is redone from the "
                           "last good state with half the step, at most this many times (0: fail at once)",
                           4, &ti->max_retries, 0, 30, NULL));
  PetscOptionsEnd();
  PetscCall(TSCreate(comm, &ti->ts));
  PetscCall(TSSetProblemType(ti->ts, TS_NONLINEAR));
  PetscCall(TSSetRHSFunction(ti->ts, NULL, RHSFunction, rhs));
  PetscCall(TSSetApplicationContext(ti->ts, rhs));
  PetscCall(TSSetFunctionDomainError(ti->ts, DomainError));
  /* a rejected step ends TSSolve with a negative reason, which the time loop handles */
  PetscCall(TSSetErrorIfStepFails(ti->ts, PETSC_FALSE));
  /* default: two-stage SSP Runge-Kutta (Heun), CFL-limited fixed steps */
  PetscCall(TSSetType(ti->ts, TSSSP));
  PetscCall(TSSSPSetType(ti->ts, TSSSPRKS2));
  PetscCall(TSSSPSetNumStages(ti->ts, 2));
  PetscCall(TSGetAdapt(ti->ts, &adapt));
  PetscCall(TSAdaptSetType(adapt, TSADAPTNONE));
  PetscCall(TSSetMaxTime(ti->ts, ti->t_end));
  PetscCall(TSSetExactFinalTime(ti->ts, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetFromOptions(ti->ts));
  /* the RHS form (dX/dt = F(X)) serves explicit methods only; an implicit TS would need a
     Jacobian csph does not provide */
  PetscCall(TSGetType(ti->ts, &type));
  for (const char *const *t = (const char *const[]){TSEULER, TSSSP, TSRK, NULL}; *t; t++)
    ok = (PetscBool)(ok || !strcmp(type, *t));
  if (!ok) {
    PetscBool help;
    PetscCall(PetscOptionsHasHelp(NULL, &help));
    if (!help)
      CsphInputError(
        comm, "-ts_type: '%s' is not an explicit method; csph's right-hand-side form needs euler, ssp or rk", type);
  }
  PetscCall(TSGetAdapt(ti->ts, &adapt));
  PetscCall(PetscObjectTypeCompare((PetscObject)adapt, TSADAPTNONE, &ti->fixed));
  PetscCall(TSGetTolerances(ti->ts, &ti->atol, NULL, &ti->rtol, NULL));
  {
    static PetscBool     registered = PETSC_FALSE;
    static PetscLogEvent ev[2];
    if (!registered) {
      PetscClassId cid;
      PetscCall(PetscClassIdRegister("csph time loop", &cid));
      PetscCall(PetscLogEventRegister("csphDecompose", cid, &ev[0]));
      PetscCall(PetscLogEventRegister("csphMigrate", cid, &ev[1]));
      registered = PETSC_TRUE;
    }
    ti->ev_decomp  = ev[0];
    ti->ev_migrate = ev[1];
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphIntegratorStepSetUp(CsphIntegrator *ti, const CsphStateLayout *L, CsphRHS *rhs, Vec X)
{
  DM shell;

  PetscFunctionBegin;
  /* a fresh DMShell per step: work vectors that TS and TSAdapt take from the DM then have the
     size of the migrated swarm */
  PetscCall(DMShellCreate(ti->comm, &shell));
  PetscCall(DMShellSetGlobalVector(shell, X));
  PetscCall(TSSetDM(ti->ts, shell));
  PetscCall(DMDestroy(&shell));
  PetscCall(TSSetRHSFunction(ti->ts, NULL, RHSFunction, rhs));
  if (!ti->fixed) {
    TSAdapt adapt;
    Vec     va, vr;
    PetscCall(TSGetAdapt(ti->ts, &adapt));
    PetscCall(TSAdaptSetStepLimits(adapt, ti->dt_min, ti->dt_cfl));
    /* the error norm per state block in its own unit */
    PetscCall(VecDuplicate(X, &va));
    PetscCall(VecDuplicate(X, &vr));
    PetscCall(CsphStateTolerances(L, &ti->scales, ti->atol, ti->rtol, va, vr));
    PetscCall(TSSetTolerances(ti->ts, PETSC_DECIDE, va, PETSC_DECIDE, vr));
    PetscCall(VecDestroy(&va));
    PetscCall(VecDestroy(&vr));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphIntegratorDestroy(CsphIntegrator *ti)
{
  PetscFunctionBegin;
  PetscCall(TSDestroy(&ti->ts));
  PetscCall(PetscFree(ti->good));
  PetscCall(CsphViewDestroy(&ti->view));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphStepCheck(CsphIntegrator *ti, const CsphDeriveCtx *dctx, const CsphDomain *dom, PetscInt n,
                             const PetscReal *X, const CsphConstants *k, PetscReal t)
{
  PetscReal     lo = PETSC_MAX_REAL, hmax, v[2];
  PetscInt      bad, at = -1;
  PetscBool     any;
  CsphDeriveCtx dc = *dctx;

  PetscFunctionBegin;
  dc.t = t;
  PetscCall(CsphViewReserve(&ti->view, n, PETSC_TRUE));
  ti->nview = n;
  CsphDerive(&dc, n, n, X, k, &ti->view, ti->view.rec, &hmax, &bad);
  ti->check = CSPH_CHECK_OK;
  PetscCall(CsphFailureAgree(ti->comm, dctx->layout, bad, X, &ti->view, k->id, t, NULL, &ti->fail, &any));
  if (any) {
    ti->check = CSPH_CHECK_BAD;
    PetscFunctionReturn(0);
  }
  /* CFL limit dt = C min_a h_a / (c_a + |U_a|) */
  for (PetscInt i = 0; i < n; i++) {
    const CsphPart *p = &ti->view.rec[i];
    PetscReal       s = ti->view.c[i] + PetscSqrtReal(CsphDot(p->u, p->u));
    /* the h of the particle's mean spacing: a stretched lattice's (-csph_h_stretch) is larger, not its step; an
       elliptic kernel's (-csph_h_aniso) short semi-axis, h_iso^2 over the long one */
    const PetscReal hi = PetscMin(p->h, dctx->eta * dctx->geom->size(p->V, p->r));
    const PetscReal h  = dctx->h_aniso > 1.0 ? hi * hi / p->h : hi;
    if (s > 0 && h / s < lo) {
      lo = h / s;
      at = i;
    }
    /* a particle moving toward a wall or the axis meets its mirror ghost at twice its speed:
       the step must resolve that approach, dt <= C d/|U_n| (d the distance to the wall) */
    for (int q = 0; q < CSPH_DIM; q++)
      for (int sd = 0; sd < 2; sd++) {
        if (!CsphDomainMirror(dom, q, sd)) continue;
        const PetscReal dist = sd ? dom->hi[q] - p->x[q] : p->x[q] - dom->lo[q];
        const PetscReal un   = sd ? p->u[q] : -p->u[q];
        if (un > 0 && dist > 0 && dist / un < lo) {
          lo = dist / un;
          at = i;
        }
      }
    /* and leaving the axis: the hoop strain rate U^r/r, integrated explicitly, must change eps by
       at most C per step (a particle thrown off the axis at r << h expanded 100 % in one step) */
    if (dctx->geom->axis && p->u[0] > 0 && p->x[0] / p->u[0] < lo) {
      lo = p->x[0] / p->u[0];
      at = i;
    }
  }
  v[0] = lo;
  v[1] = -hmax;
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, v, 2, MPIU_REAL, MPIU_MIN, ti->comm));
  ti->dt_cfl = ti->cfl * v[0];
  ti->hmax   = -v[1];
  if (ti->dt_cfl < ti->dt_min) { /* the particle that limits the step names the failure */
    ti->check = CSPH_CHECK_DT;
    PetscCall(CsphFailureAgree(ti->comm, dctx->layout, at >= 0 && lo == v[0] ? at : -1, X, &ti->view, k->id, t,
                               "time step below -csph_dt_min", &ti->fail, &any));
  }
  PetscFunctionReturn(0);
}
