/* The right-hand side of the particle ODE system: halo, derived quantities, mirror ghosts,
   pair loop, per-particle geometric sources (method.md eqs. 12-14). */
#include <csph/sim.h>

const char *CsphEnergyNames[] = {"total", "internal", NULL};

/* Groups owned + halo particles by material, so the EOS runs over arrays per material. */
static void GroupByMaterial(CsphWork *w, PetscInt n, PetscInt nmat)
{
  for (PetscInt m = 0; m <= nmat; m++) w->matstart[m] = 0;
  for (PetscInt i = 0; i < n; i++) w->matstart[w->mat[i] + 1]++;
  for (PetscInt m = 0; m < nmat; m++) w->matstart[m + 1] += w->matstart[m];
  {
    PetscInt pos[CSPH_MAX_MATERIALS];
    for (PetscInt m = 0; m < nmat; m++) pos[m] = w->matstart[m];
    for (PetscInt i = 0; i < n; i++) w->matidx[pos[w->mat[i]]++] = i;
  }
}

/* Density, energy, EOS, smoothing length h = eta sqrt(S) (S the cross-section area), volume
   factor and near-axis weight for the first n particles of the work arrays. */
PetscErrorCode CsphDerive(CsphSim *sim, PetscInt n)
{
  CsphWork       *w    = &sim->w;
  const PetscBool axi  = sim->geom == CSPH_GEOM_AXISYMMETRIC;
  const PetscReal g    = axi ? 2.0 * PETSC_PI : 1.0;
  PetscReal       hmax = 0.0;
  PetscReal      *rho  = w->rho;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_derive, 0, 0, 0, 0));
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *s = &w->st[i * CSPH_NSTATE];
    const PetscReal  k = 0.5 * (s[CSPH_UX] * s[CSPH_UX] + s[CSPH_UY] * s[CSPH_UY]);
    rho[i]             = w->rho0[i] * PetscExpReal(-s[CSPH_EPS]);
    w->e[i]            = sim->energy == CSPH_ENERGY_INTERNAL ? s[CSPH_E] : s[CSPH_E] - k;
    /* E - |U|^2/2 of a cold gas (e = 0) carries the round-off of E's pair sums, of order
       1e-13 |U|^2 after a few steps: below 1e-10 of the kinetic energy it is taken as 0 */
    if (w->e[i] < 0 && w->e[i] > -1e-10 * k) w->e[i] = 0;
  }
  GroupByMaterial(w, n, sim->scene.nmat);
  for (PetscInt m = 0; m < sim->scene.nmat; m++) {
    const CsphMaterial *mat = &sim->scene.mat[m];
    mat->eos->eval(mat, w->matstart[m + 1] - w->matstart[m], w->matidx + w->matstart[m], rho, w->e, w->P, w->c);
  }
  sim->fail.local = PETSC_FALSE;
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *s = &w->st[i * CSPH_NSTATE];
    CsphPart        *p = &w->pu[i];
    const PetscReal  r = axi ? s[CSPH_X] : 1.0;
    /* admissibility of owned particles: rho > 0, c^2 >= 0 (the EOS flags c = -1), r > 0, finite
       (a NaN anywhere in the state reaches rho or c) */
    if (i < w->nown && !(rho[i] > 0 && w->c[i] >= 0 && r > 0 && !PetscIsInfOrNanReal(s[CSPH_X] + s[CSPH_Y] + s[CSPH_UX] + s[CSPH_UY] + s[CSPH_E])) &&
        (!sim->fail.local || w->id[i] < w->id[sim->fail.lid])) {
      sim->fail.local = PETSC_TRUE;
      sim->fail.lid   = i;
    }
    p->x[0]            = s[CSPH_X];
    p->x[1]            = s[CSPH_Y];
    p->u[0]            = s[CSPH_UX];
    p->u[1]            = s[CSPH_UY];
    p->rho             = rho[i];
    p->P               = w->P[i];
    p->Z               = rho[i] * w->c[i];
    p->V               = w->mass[i] / (g * rho[i]);
    p->r               = r;
    p->h               = PetscMin(sim->eta * PetscSqrtReal(p->V / r), sim->h_max);
    p->beta            = axi && sim->scheme.conservative ? CsphAxisWeight(r, p->h, sim->axis_zone, sim->axis_blend) : 0.0;
    p->src             = i;
    p->mat             = w->mat[i];
    hmax               = PetscMax(hmax, p->h);
  }
  w->hmax = hmax;
  PetscCall(PetscLogEventEnd(sim->ev_derive, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* Per-particle geometric terms; blended with beta near the axis (docs/method-notes.md). */
void CsphSources(const CsphSim *sim, PetscReal *F)
{
  const CsphWork *w = &sim->w;
  if (sim->geom != CSPH_GEOM_AXISYMMETRIC) return;
  for (PetscInt i = 0; i < w->nown; i++) {
    const CsphPart *p  = &w->pu[i];
    PetscReal      *f  = &F[i * CSPH_NSTATE];
    const PetscReal ir = 1.0 / p->r, ur = p->u[0];
    const PetscReal w0 = sim->scheme.conservative ? p->beta : 1.0; /* weight of the f = 1 scheme */
    f[CSPH_EPS] += ur * ir;
    f[CSPH_UX] += (1.0 - w0) * p->P / p->rho * ir;
    f[CSPH_E] -= w0 * p->P * ur / p->rho * ir;
  }
}

PetscErrorCode CsphRHSLocal(CsphSim *sim, const PetscReal *X, PetscReal *F)
{
  CsphWork *w = &sim->w;
  PetscInt  n = w->nown;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_rhs, 0, 0, 0, 0));
  PetscCall(PetscArraycpy(w->st, X, (size_t)n * CSPH_NSTATE));
  PetscCall(CsphHaloState(sim, X));
  PetscCall(CsphDerive(sim, n + w->nhalo));
  PetscCall(CsphFailureCheck(sim, sim->t_stage, NULL));
  if (sim->fail.set) PetscFunctionReturn(CSPH_ERR_FAIL); /* collective: every rank returns here */
  /* the same cell size on every rank (see CsphCellListBuild) */
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &w->hmax, 1, MPIU_REAL, MPIU_MAX, sim->comm));
  PetscCall(CsphAddMirrors(sim));
  PetscCall(CsphSortParticles(sim));
  if (sim->reconstruction != CSPH_RECON_NONE || sim->correction != CSPH_CORR_NONE) PetscCall(CsphGradients(sim));
  PetscCall(CsphPairLoop(sim));
  for (PetscInt k = 0; k < w->nall; k++) {
    const PetscInt i = w->ps[k].src;
    if (i >= n) continue;
    PetscReal *f = &F[i * CSPH_NSTATE];
    f[CSPH_X]    = w->ps[k].u[0];
    f[CSPH_Y]    = w->ps[k].u[1];
    f[CSPH_UX]   = w->acc[k].du[0];
    f[CSPH_UY]   = w->acc[k].du[1];
    f[CSPH_EPS]  = w->acc[k].deps;
    f[CSPH_E]    = w->acc[k].dE;
  }
  CsphSources(sim, F);
  if (sim->energy == CSPH_ENERGY_INTERNAL)
    for (PetscInt i = 0; i < n; i++) {
      PetscReal *f = &F[i * CSPH_NSTATE];
      const PetscReal *s = &X[i * CSPH_NSTATE];
      f[CSPH_E] -= s[CSPH_UX] * f[CSPH_UX] + s[CSPH_UY] * f[CSPH_UY]; /* de = dE - U.dU */
    }
  PetscCall(PetscLogEventEnd(sim->ev_rhs, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphRHS(TS ts, PetscReal t, Vec X, Vec F, void *ctx)
{
  CsphSim           *sim = (CsphSim *)ctx;
  const PetscScalar *x;
  PetscScalar       *f;

  PetscFunctionBegin;
  (void)ts;
  sim->t_stage = t;
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayWrite(F, &f));
  PetscCall(CsphRHSLocal(sim, x, f));
  PetscCall(VecRestoreArrayWrite(F, &f));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

/* CFL limit dt = C min_a h_a / (c_a + |U_a|) over owned particles, collective. */
PetscErrorCode CsphComputeDt(CsphSim *sim, const PetscReal *X, PetscReal *dt)
{
  CsphWork *w  = &sim->w;
  PetscReal lo = PETSC_MAX_REAL;

  PetscFunctionBegin;
  PetscInt  at = -1;
  PetscCall(PetscArraycpy(w->st, X, (size_t)w->nown * CSPH_NSTATE));
  PetscCall(CsphDerive(sim, w->nown));
  PetscCall(CsphFailureCheck(sim, sim->loop.t, NULL));
  if (sim->fail.set) PetscFunctionReturn(CSPH_ERR_FAIL);
  for (PetscInt i = 0; i < w->nown; i++) {
    const CsphPart *p = &w->pu[i];
    PetscReal       s = w->c[i] + PetscSqrtReal(p->u[0] * p->u[0] + p->u[1] * p->u[1]);
    if (s > 0 && p->h / s < lo) { lo = p->h / s; at = i; }
    /* a particle moving toward a wall or the axis meets its mirror ghost at twice its speed:
       the step must resolve that approach, dt <= C d/|U_n| (d the distance to the wall) */
    for (int k = 0; k < 2; k++)
      for (int sd = 0; sd < 2; sd++) {
        if (!CsphDomainMirror(&sim->domain, k, sd)) continue;
        const PetscReal dist = sd ? sim->domain.hi[k] - p->x[k] : p->x[k] - sim->domain.lo[k];
        const PetscReal un   = sd ? p->u[k] : -p->u[k];
        if (un > 0 && dist > 0 && dist / un < lo) { lo = dist / un; at = i; }
      }
  }
  {
    PetscReal in = lo, glo;
    PetscCall(MPIU_Allreduce(&in, &glo, 1, MPIU_REAL, MPIU_MIN, sim->comm));
    *dt = sim->cfl * glo;
    if (*dt < sim->dt_min) {
      /* the particle that limits the step names the failure */
      sim->fail.local = (PetscBool)(at >= 0 && in == glo);
      sim->fail.lid   = at;
      PetscCall(CsphFailureCheck(sim, sim->loop.t, "time step below -csph_dt_min"));
      PetscFunctionReturn(CSPH_ERR_FAIL);
    }
  }
  PetscFunctionReturn(0);
}

/* Collective: if any rank flagged a particle, fill sim->fail with the lowest-id one. */
PetscErrorCode CsphFailureCheck(CsphSim *sim, PetscReal t, const char *what)
{
  CsphFailure *f = &sim->fail;
  PetscInt     id = f->local ? sim->w.id[f->lid] : PETSC_MAX_INT, gid;
  PetscReal    buf[8] = {0, 0, 0, 0, 0, 0, 0, 0};

  PetscFunctionBegin;
  PetscCall(MPIU_Allreduce(&id, &gid, 1, MPIU_INT, MPI_MIN, sim->comm));
  if (gid == PETSC_MAX_INT) PetscFunctionReturn(0);
  if (f->local && id == gid) {
    const PetscInt   i = f->lid;
    const PetscReal *s = &sim->w.st[i * CSPH_NSTATE];
    buf[0] = s[CSPH_X]; buf[1] = s[CSPH_Y]; buf[2] = s[CSPH_UX]; buf[3] = s[CSPH_UY];
    buf[4] = sim->w.rho[i]; buf[5] = sim->w.e[i]; buf[6] = sim->w.P[i];
    buf[7] = !(buf[4] > 0) ? 1 : (sim->w.c[i] < 0 ? 2 : (PetscIsInfOrNanReal(s[CSPH_X] + s[CSPH_Y] + s[CSPH_UX] + s[CSPH_UY] + s[CSPH_EPS] + s[CSPH_E]) ? 3 : 4));
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, buf, 8, MPIU_REAL, MPIU_SUM, sim->comm));
  f->set = PETSC_TRUE;
  f->id  = gid;
  f->t   = t;
  f->x[0] = buf[0]; f->x[1] = buf[1]; f->u[0] = buf[2]; f->u[1] = buf[3];
  f->rho = buf[4]; f->e = buf[5]; f->P = buf[6];
  if (what) PetscCall(PetscStrncpy(f->what, what, sizeof(f->what)));
  else {
    static const char *why[] = {"", "non-positive density", "negative squared sound speed (internal energy too low)", "non-finite state", "particle on or across the axis"};
    PetscCall(PetscStrncpy(f->what, why[(int)buf[7]], sizeof(f->what)));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphTotalsCompute(CsphSim *sim, const PetscReal *X, CsphTotals *t)
{
  PetscReal s[4] = {0, 0, 0, 0};

  PetscFunctionBegin;
  for (PetscInt i = 0; i < sim->w.nown; i++) {
    const PetscReal m = sim->w.mass[i], *x = &X[i * CSPH_NSTATE];
    s[0] += m;
    s[1] += m * x[CSPH_UX];
    s[2] += m * x[CSPH_UY];
    s[3] += m * (x[CSPH_E] + (sim->energy == CSPH_ENERGY_INTERNAL ? 0.5 * (x[CSPH_UX] * x[CSPH_UX] + x[CSPH_UY] * x[CSPH_UY]) : 0.0));
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, s, 4, MPIU_REAL, MPIU_SUM, sim->comm));
  t->mass = s[0]; t->mom[0] = s[1]; t->mom[1] = s[2]; t->energy = s[3];
  PetscFunctionReturn(0);
}
