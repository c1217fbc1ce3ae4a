/* The derivation steps of include/csph/derive.h. */
#include <csph/derive.h>

PetscErrorCode CsphViewReserve(CsphView *v, PetscInt n, PetscBool records)
{
  PetscFunctionBegin;
  if (n <= v->cap && (!records || v->rec)) PetscFunctionReturn(0);
  PetscCall(CsphViewDestroy(v));
  v->cap = n + n / 8 + 64;
  PetscCall(
    PetscMalloc6(v->cap, &v->rho, v->cap, &v->e, v->cap, &v->P, v->cap, &v->c, v->cap, &v->matidx, v->cap, &v->derr));
  PetscCall(PetscMalloc5(v->cap, &v->G, v->cap, &v->vm, v->cap, &v->T, v->cap, &v->burn, v->cap, &v->rhomax));
  if (records) PetscCall(PetscMalloc1(v->cap, &v->rec));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphViewDestroy(CsphView *v)
{
  PetscFunctionBegin;
  if (v->cap) PetscCall(PetscFree6(v->rho, v->e, v->P, v->c, v->matidx, v->derr));
  if (v->cap) PetscCall(PetscFree5(v->G, v->vm, v->T, v->burn, v->rhomax));
  PetscCall(PetscFree(v->rec));
  v->cap = 0;
  PetscFunctionReturn(0);
}

/* rho = rho0 exp(-eps); e from the energy slot (E - |U|^2/2 in the total form); rho_max = rho0 exp(crush). */
void CsphDeriveDensityEnergy(const CsphStateLayout *L, PetscInt n, const PetscReal *st, const PetscReal *rho0,
                             PetscReal *rho, PetscReal *e, PetscReal *rhomax)
{
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *s = &st[i * L->bs];
    const PetscReal  k = CsphStateKinetic(L, s);
    rho[i]             = rho0[i] * PetscExpReal(-s[L->eps]);
    e[i]               = CsphStateInternal(L, s, k);
    /* E - |U|^2/2 of a cold gas (e = 0) carries the round-off of E's pair sums, of order
       1e-13 |U|^2 after a few steps: below 1e-10 of the kinetic energy it is taken as 0 */
    if (e[i] < 0 && e[i] > -1e-10 * k) e[i] = 0;
    rhomax[i] = L->crush >= 0 ? rho0[i] * PetscExpReal(s[L->crush]) : rho[i];
  }
}

/* Groups the particles by material, then one EOS call per material over its index list. */
void CsphDeriveEOS(const CsphMaterials *mats, PetscInt n, const PetscInt *mat, CsphView *v)
{
  PetscInt *start = v->matstart, pos[CSPH_MAX_MATERIALS];
  for (PetscInt m = 0; m <= mats->nmat; m++) start[m] = 0;
  for (PetscInt i = 0; i < n; i++) start[mat[i] + 1]++;
  for (PetscInt m = 0; m < mats->nmat; m++) start[m + 1] += start[m];
  for (PetscInt m = 0; m < mats->nmat; m++) pos[m] = start[m];
  for (PetscInt i = 0; i < n; i++) v->matidx[pos[mat[i]]++] = i;
  for (PetscInt m = 0; m < mats->nmat; m++) {
    const CsphMaterial *mm = &mats->mat[m];
    mm->ops.eval(mm, start[m + 1] - start[m], v->matidx + start[m], v->rho, v->e, v->rhomax, v->P, v->c);
  }
}

void CsphDeriveStrength(const CsphMaterials *mats, const CsphStateLayout *L, const PetscReal *st, CsphView *v)
{
  if (L->nstress <= 0) return;
  for (PetscInt m = 0; m < mats->nmat; m++) {
    const CsphStrength *s   = &mats->strength[m];
    const PetscInt     *idx = v->matidx + v->matstart[m], nm = v->matstart[m + 1] - v->matstart[m];
    for (PetscInt k = 0; k < nm; k++) {
      const PetscInt i = idx[k];
      PetscReal      G = 0.0, Y;
      if (s->ops.moduli) {
        const PetscReal  *row = &st[i * L->bs];
        CsphStrengthState q   = CsphViewStrengthState(v, L, row, i, v->rho[i] * v->c[i] * v->c[i]);
        s->ops.moduli(s, &q, &G, &Y);
        if (v->c[i] >= 0) v->c[i] = PetscSqrtReal(v->c[i] * v->c[i] + 4.0 * G / (3.0 * v->rho[i]));
      }
      v->G[i] = G;
    }
  }
}
void CsphDeriveBurn(const CsphMaterials *mats, PetscReal t, const PetscReal *tl, const PetscReal *rho0, CsphView *v,
                    CsphPart *rec)
{
  for (PetscInt m = 0; m < mats->nmat; m++) {
    const CsphBurn *b   = &mats->mat[m].burn;
    const PetscInt *idx = v->matidx + v->matstart[m], nm = v->matstart[m + 1] - v->matstart[m];
    if (b->mode != CSPH_BURN_PROGRAMMED) {
      for (PetscInt k = 0; k < nm; k++) v->burn[idx[k]] = b->mode == CSPH_BURN_INSTANT ? 1.0 : 0.0;
      continue;
    }
    for (PetscInt k = 0; k < nm; k++) {
      const PetscInt i = idx[k];
      v->burn[i]       = CsphBurnFraction(b, t, tl[i], rec[i].h, rho0[i] / v->rho[i]);
      v->P[i] *= v->burn[i];
      rec[i].P = v->P[i];
    }
  }
}

/* Position, velocity, rho, P, impedance Z = rho c, index and material of each record. */
void CsphDeriveRecords(const CsphStateLayout *L, PetscInt n, const PetscReal *st, const CsphView *v,
                       const PetscInt *mat, CsphPart *rec)
{
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *s = &st[i * L->bs];
    CsphPart        *p = &rec[i];
    for (int d = 0; d < CSPH_DIM; d++) {
      p->x[d] = s[L->x + d];
      p->u[d] = s[L->u + d];
    }
    p->rho = v->rho[i];
    p->P   = v->P[i];
    p->Z   = v->rho[i] * v->c[i];
    p->src = i;
    p->mat = mat[i];
  }
}

/* Volume V = m/(g rho) and radius of each record (geometry). */
void CsphDeriveMeasures(const CsphGeometry *geom, PetscInt n, const PetscReal *mass, CsphPart *rec)
{
  const PetscReal g = geom->g;
  for (PetscInt i = 0; i < n; i++) {
    CsphPart *p = &rec[i];
    p->V        = mass[i] / (g * p->rho);
    p->r        = geom->radius(p->x);
  }
}

/* The stretch of -csph_h_stretch (include/csph/derive.h) */
PetscReal CsphStretchFactor(const PetscReal *D)
{
  PetscReal F[CSPH_DIM][CSPH_DIM], C[CSPH_DIM][CSPH_DIM], lmax, det;
  for (int i = 0; i < CSPH_DIM; i++)
    for (int j = 0; j < CSPH_DIM; j++) F[i][j] = D[i * CSPH_DIM + j] + (i == j);
  for (int i = 0; i < CSPH_DIM; i++)
    for (int j = 0; j < CSPH_DIM; j++) {
      C[i][j] = 0.0;
      for (int k = 0; k < CSPH_DIM; k++) C[i][j] += F[k][i] * F[k][j];
    }
#if CSPH_DIM == 2
  det               = PetscAbsReal(F[0][0] * F[1][1] - F[0][1] * F[1][0]);
  lmax              = 0.5 * (C[0][0] + C[1][1]) + PetscSqrtReal(0.25 * PetscSqr(C[0][0] - C[1][1]) + C[0][1] * C[0][1]);
  const PetscReal f = PetscSqrtReal(lmax / det);
#else
  det = PetscAbsReal(F[0][0] * (F[1][1] * F[2][2] - F[1][2] * F[2][1]) -
                     F[0][1] * (F[1][0] * F[2][2] - F[1][2] * F[2][0]) +
                     F[0][2] * (F[1][0] * F[2][1] - F[1][1] * F[2][0]));
  { /* largest eigenvalue of the symmetric C (the trigonometric form) */
    const PetscReal p1 = C[0][1] * C[0][1] + C[0][2] * C[0][2] + C[1][2] * C[1][2],
                    q  = (C[0][0] + C[1][1] + C[2][2]) / 3;
    const PetscReal p2 = PetscSqr(C[0][0] - q) + PetscSqr(C[1][1] - q) + PetscSqr(C[2][2] - q) + 2 * p1;
    const PetscReal p  = PetscSqrtReal(p2 / 6);
    if (p <= 0) lmax = q;
    else {
      PetscReal B[3][3];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) B[i][j] = (C[i][j] - (i == j) * q) / p;
      const PetscReal r = 0.5 * (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
                                 B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
                                 B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]));
      lmax              = q + 2 * p * PetscCosReal(PetscAcosReal(PetscMin(PetscMax(r, -1.0), 1.0)) / 3);
    }
  }
  const PetscReal f = PetscSqrtReal(lmax) / PetscCbrtReal(det);
#endif
  return PetscIsInfOrNanReal(f) ? PETSC_MAX_REAL : PetscMax(f, 1.0); /* a degenerate F: as stretched as can be */
}
PetscReal CsphAnisoRatio(const PetscReal *D, PetscReal rmax, PetscReal v1[CSPH_DIM])
{
#if CSPH_DIM == 2
  const PetscReal F00 = 1.0 + D[0], F01 = D[1], F10 = D[2], F11 = 1.0 + D[3];
  const PetscReal Bxx = F00 * F00 + F01 * F01, Bxy = F00 * F10 + F01 * F11, Byy = F10 * F10 + F11 * F11;
  const PetscReal m = 0.5 * (Bxx + Byy), w = PetscSqrtReal(0.25 * PetscSqr(Bxx - Byy) + Bxy * Bxy);
  const PetscReal l1 = m + w, l2 = PetscMax(m - w, 0.0);
  /* the eigenvector of l1: (Bxy, l1 - Bxx) or (l1 - Byy, Bxy), whichever is longer (round-off) */
  PetscReal x = Bxy, y = l1 - Bxx;
  if (PetscAbsReal(l1 - Byy) > PetscAbsReal(y)) x = l1 - Byy, y = Bxy;
  const PetscReal nv    = PetscSqrtReal(x * x + y * y);
  v1[0]                 = nv > 0 ? x / nv : 1.0;
  v1[1]                 = nv > 0 ? y / nv : 0.0;
  const PetscReal ratio = l2 > 0 ? PetscSqrtReal(l1 / l2) : PETSC_MAX_REAL;
  return PetscMin(PetscMax(ratio, 1.0), rmax);
#else
  (void)D;
  (void)rmax;
  for (int d = 0; d < CSPH_DIM; d++) v1[d] = d == 0;
  return 1.0;
#endif
}
void CsphAnisoG(const PetscReal *D, PetscReal rmax, PetscReal a1, PetscReal G[CSPH_NSYM])
{
  PetscReal       v[CSPH_DIM];
  const PetscReal ratio = CsphAnisoRatio(D, rmax, v), g1 = 1.0 / a1, g2 = ratio / a1;
#if CSPH_DIM == 2
  /* G = g1 v1 v1^T + g2 v2 v2^T, v2 = (-v1y, v1x) */
  G[0] = g1 * v[0] * v[0] + g2 * v[1] * v[1];
  G[1] = (g1 - g2) * v[0] * v[1];
  G[2] = g1 * v[1] * v[1] + g2 * v[0] * v[0];
#else
  for (int c = 0; c < CSPH_NSYM; c++) G[c] = CsphSymRow(c) == CsphSymCol(c) ? g1 : 0.0;
  (void)g2;
#endif
}
PetscReal CsphStretchH(const PetscReal *D, PetscReal eta, PetscReal fmax)
{
  return PetscMin(PetscMax(1.0, CsphStretchFactor(D) * CSPH_STRETCH_KAPPA / (2.0 * eta)), fmax);
}

/* h = min(eta size(V, r), h_max) (2-D: size = sqrt of the cross-section); returns the largest.
   With held (-csph_h_max_weight) a particle whose h the cap holds keeps as V, its weight in every
   kernel sum, the volume that h can hold: V (h_max/h_u)^D, h_u = eta size(V, r) and size being V^(1/D). A near-vacuum
   particle's own V grows without bound while its kernel does not, and as a weight it made every neighbour's strain rate
   and gradient grow with it (a blast centre at the cap: the neighbours expanded to rho = 1e-37 in 70 us); the
   particle's own rates are scaled to match (CsphRHSEvaluate, docs/method-notes.md 17). */
PetscReal CsphDeriveSmoothing(const CsphDeriveCtx *ctx, const PetscReal *st, PetscInt n, CsphPart *rec)
{
  const CsphStateLayout *L     = ctx->layout;
  const PetscReal        h_max = ctx->h_max;
  const PetscBool        held = ctx->cap_held, stretch = (PetscBool)(L->stretch >= 0);
  PetscReal              hmax = 0.0;
  for (PetscInt i = 0; i < n; i++) {
    CsphPart *p  = &rec[i];
    PetscReal hu = ctx->eta * ctx->geom->size(p->V, p->r);
    if (stretch && !ctx->mats->strength[p->mat].ops.moduli) {
      PetscReal v1[CSPH_DIM];
      /* the elliptic kernel's long semi-axis (the pair search's reach): eta sqrt(S) sqrt(ratio) */
      if (ctx->h_aniso > 1.0) hu *= PetscSqrtReal(CsphAnisoRatio(&st[i * L->bs + L->stretch], ctx->h_aniso, v1));
      else hu *= CsphStretchH(&st[i * L->bs + L->stretch], ctx->eta, ctx->h_stretch);
    }
    if (hu > h_max) {
      p->h = h_max;
      if (held) p->V *= PetscPowRealInt(h_max / hu, CSPH_DIM);
    } else p->h = hu;
    hmax = PetscMax(hmax, p->h);
  }
  return hmax;
}

PetscInt CsphDeriveFirstInadmissible(const CsphStateLayout *L, PetscInt n, const PetscReal *st, const CsphView *v,
                                     const CsphPart *rec, const PetscInt *id)
{
  PetscInt bad = -1;
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *s   = &st[i * L->bs];
    PetscReal        sum = 0.0; /* a NaN anywhere in the state reaches rho, c or this sum */
    for (PetscInt k = 0; k < L->bs; k++)
      if (k != L->eps) sum += s[k];
    if (!(v->rho[i] > 0 && v->c[i] >= 0 && rec[i].r > 0 && !PetscIsInfOrNanReal(sum)) && (bad < 0 || id[i] < id[bad]))
      bad = i;
  }
  return bad;
}

void CsphDerive(const CsphDeriveCtx *ctx, PetscInt n, PetscInt nown, const PetscReal *st, const CsphConstants *k,
                CsphView *v, CsphPart *rec, PetscReal *hmax, PetscInt *bad)
{
  CsphDeriveDensityEnergy(ctx->layout, n, st, k->rho0, v->rho, v->e, v->rhomax);
  CsphDeriveEOS(ctx->mats, n, k->mat, v);
  CsphDeriveStrength(ctx->mats, ctx->layout, st, v);
  CsphDeriveRecords(ctx->layout, n, st, v, k->mat, rec);
  CsphDeriveMeasures(ctx->geom, n, k->mass, rec);
  *hmax = CsphDeriveSmoothing(ctx, st, n, rec);
  CsphDeriveBurn(ctx->mats, ctx->t, k->tl, k->rho0, v, rec);
  ctx->geom->axis_weight(ctx->scheme, ctx->axis_zone, ctx->axis_blend, n, rec);
  *bad = CsphDeriveFirstInadmissible(ctx->layout, nown, st, v, rec, k->id);
}
