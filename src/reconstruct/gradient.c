/* The gradient pass of MUSCL / kernel-gradient correction: L_a and the corrected gradients of
   rho, P, U for owned particles (one pair walk), then to the halo (PetscSF) and to mirror
   ghosts (reflected), so the force pass finds them for every particle it meets. */
#include <csph/rhs.h>
#include "../neighbours/walk.h"

typedef struct {
  const CsphPart      *ps;
  const CsphSolidPart *ss; /* solids: the stress of each record */
  CsphStressGrad      *sg; /* ... its uncorrected gradient sums */
  CsphGrad            *g;  /* raw sums: Li holds L, g the uncorrected sums */
  const CsphAnisoPart *as; /* -csph_h_aniso: the records' inverse smoothing tensors (NULL: isotropic) */
  CsphFullL           *lf; /* ... -csph_h_aniso_form gradient: the raw full L per sorted record (NULL: L symmetric) */
  CsphKernelType       kt;
  PetscReal            sigma;
} GradCtx;

static inline void PairGradAny(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab,
                               void *vctx, PetscBool solid)
{
  GradCtx        *ctx = (GradCtx *)vctx;
  const CsphPart *a = &ctx->ps[i], *b = &ctx->ps[j];
  const PetscReal Sa = a->V / a->r, Sb = b->V / b->r;
  PetscReal       g[CSPH_DIM], l[CSPH_NSYM], dq[CSPH_NQ];
  CsphGrad       *ga = &ctx->g[i], *gb = &ctx->g[j];

  const PetscReal d = PetscSqrtReal(r2), q = d / hab;
  if (ctx->lf) { /* the true gradient: L = sum S grad W (x) (x_b - x_a) is not symmetric */
    PetscReal       e[CSPH_DIM];
    const PetscReal gt = CsphAnisoGradTrue(ctx->kt, ctx->sigma, ctx->as[i].G, ctx->as[j].G, dx, e);
    if (gt == 0.0) return; /* outside the ellipse */
    for (int k = 0; k < CSPH_DIM; k++) g[k] = gt * e[k];
    for (int m = 0; m < CSPH_DIM; m++)
      for (int k = 0; k < CSPH_DIM; k++) {
        ctx->lf[i].L[m * CSPH_DIM + k] -= Sb * g[m] * dx[k];
        ctx->lf[j].L[m * CSPH_DIM + k] -= Sa * g[m] * dx[k];
      }
  } else {
    const PetscReal gw = ctx->as
                           ? CsphAnisoGrad(ctx->kt, ctx->sigma, ctx->as[i].G, ctx->as[j].G, dx, d) / d
                           : ctx->sigma * CsphKerneldWq(ctx->kt, q) / (CsphHPowGrad(hab) * d); /* grad_a W = gw dx */
    if (gw == 0.0) return; /* -csph_h_aniso: outside the ellipse */
    for (int k = 0; k < CSPH_DIM; k++) g[k] = gw * dx[k];
  }
  /* (x_b - x_a) = -dx; L += S grad W (x) (x_b - x_a); both particles get the same form */
  for (int c = 0; c < CSPH_NSYM; c++) l[c] = -g[CsphSymRow(c)] * dx[CsphSymCol(c)];
  dq[CSPH_Q_RHO] = b->rho - a->rho;
  dq[CSPH_Q_P]   = b->P - a->P;
  for (int k = 0; k < CSPH_DIM; k++) dq[CSPH_Q_U + k] = b->u[k] - a->u[k];
  for (int c = 0; c < CSPH_NSYM; c++) {
    ga->Li[c] += Sb * l[c];
    gb->Li[c] += Sa * l[c];
  }
  for (int k = 0; k < CSPH_NQ; k++)
    for (int m = 0; m < CSPH_DIM; m++) {
      ga->g[k][m] += Sb * dq[k] * g[m];
      gb->g[k][m] += Sa * dq[k] * g[m];
    }
  if (solid)
    for (int c = 0; c < CSPH_NSYM; c++) {
      const PetscReal dS = ctx->ss[j].S[c] - ctx->ss[i].S[c];
      for (int m = 0; m < CSPH_DIM; m++) {
        ctx->sg[i].g[c][m] += Sb * dS * g[m];
        ctx->sg[j].g[c][m] += Sa * dS * g[m];
      }
    }
}
static inline void PairGrad(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab, void *c)
{
  PairGradAny(i, j, dx, r2, hab, c, PETSC_FALSE);
}
static inline void PairGradSolid(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab,
                                 void *c)
{
  PairGradAny(i, j, dx, r2, hab, c, PETSC_TRUE);
}

/* -csph_h_aniso_form gradient (2-D): the full L's inverse, where L's symmetric part is not below the clamp, and the
   gradients corrected with it; elsewhere the symmetric clamped inverse the isotropic scheme uses */
static void FullInverse(const CsphFullL *raw, PetscReal emin, CsphGrad *out, const CsphGrad *sums, CsphFullL *inv)
{
#if CSPH_DIM == 2
  const PetscReal *L = raw->L, det = L[0] * L[3] - L[1] * L[2];
  const PetscReal  m = 0.5 * (L[0] + L[3]), s = 0.5 * (L[1] + L[2]);
  const PetscReal  l2 = m - PetscSqrtReal(0.25 * PetscSqr(L[0] - L[3]) + s * s);
  if (l2 >= emin && det > 0) {
    inv->L[0] = L[3] / det, inv->L[1] = -L[1] / det, inv->L[2] = -L[2] / det, inv->L[3] = L[0] / det;
    for (int q = 0; q < CSPH_NQ; q++)
      for (int a = 0; a < 2; a++) out->g[q][a] = inv->L[2 * a] * sums->g[q][0] + inv->L[2 * a + 1] * sums->g[q][1];
    return;
  }
#else
  (void)raw, (void)emin, (void)sums;
#endif
  for (int c = 0; c < CSPH_NSYM; c++)
    inv->L[CsphSymRow(c) * CSPH_DIM + CsphSymCol(c)] = inv->L[CsphSymCol(c) * CSPH_DIM + CsphSymRow(c)] = out->Li[c];
}

PetscErrorCode CsphRHSGradients(CsphRHS *r)
{
  const CsphRecords *rec   = &r->rec;
  const PetscBool    solid = (PetscBool)(r->L->nstress > 0 && r->ph->reconstruction == CSPH_RECON_MUSCL);
  GradCtx            ctx;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(r->ev.grad, 0, 0, 0, 0));
  PetscCall(PetscArrayzero(r->gs, rec->n));
  ctx.ps    = r->ps;
  ctx.g     = r->gs;
  ctx.kt    = r->ph->kernel.type;
  ctx.sigma = r->ph->kernel.sigma;
  ctx.ss    = r->ss;
  ctx.sg    = r->sgs;
  ctx.as    = r->as;
  ctx.lf    = r->ls;
  if (ctx.lf) PetscCall(PetscArrayzero(r->ls, rec->n));
  if (solid) {
    PetscCall(PetscArrayzero(r->sgs, rec->n));
    CsphCellWalk(&r->cl, r->ps, PairGradSolid, &ctx);
  } else CsphCellWalk(&r->cl, r->ps, PairGrad, &ctx);
  /* owned: invert L (guarded), correct the gradients, store by particle index */
  for (PetscInt k = 0; k < rec->n; k++) {
    const PetscInt i = r->ps[k].src;
    if (i >= rec->nown) continue;
    const CsphGrad *raw = &r->gs[k];
    CsphGrad       *out = &r->gu[i];
    CsphSymInverseClamped(raw->Li, r->ph->kgc_eig_min, out->Li);
    for (int q = 0; q < CSPH_NQ; q++) CsphSymMult(out->Li, raw->g[q], out->g[q]);
    if (ctx.lf) FullInverse(&r->ls[k], r->ph->kgc_eig_min, out, raw, &r->lu[i]);
    if (solid)
      for (int c = 0; c < CSPH_NSYM; c++) CsphSymMult(out->Li, r->sgs[k].g[c], r->sgu[i].g[c]);
  }
  /* halo, then mirrors (in creation order, so a corner ghost follows its source) */
  PetscCall(PetscLogEventBegin(r->ev.halo, 0, 0, 0, 0));
  PetscCall(CsphHaloGrad(r->halo, r->gu, sizeof(CsphGrad)));
  if (solid) PetscCall(CsphHaloGrad(r->halo, r->sgu, sizeof(CsphStressGrad)));
  if (ctx.lf) PetscCall(CsphHaloGrad(r->halo, r->lu, sizeof(CsphFullL)));
  PetscCall(PetscLogEventEnd(r->ev.halo, 0, 0, 0, 0));
  for (PetscInt m = rec->nown + rec->nhalo; m < rec->n; m++) {
    r->gu[m]               = r->gu[rec->msrc[m]];
    const PetscBool noslip = (PetscBool)(rec->mbc[m] == CSPH_BC_NOSLIP);
    CsphGradReflect(&r->gu[m], rec->mdim[m], noslip);
    if (solid) {
      r->sgu[m] = r->sgu[rec->msrc[m]];
      CsphStressGradReflect(&r->sgu[m], rec->mdim[m], noslip);
    }
    if (ctx.lf) {
      r->lu[m] = r->lu[rec->msrc[m]];
      CsphParityReflect(CSPH_PARITY_TENSOR, rec->mdim[m], r->lu[m].L);
    }
  }
  for (PetscInt k = 0; k < rec->n; k++) r->gs[k] = r->gu[r->cl.order[k]];
  for (PetscInt k = 0; k < rec->n && solid; k++) r->sgs[k] = r->sgu[r->cl.order[k]];
  for (PetscInt k = 0; k < rec->n && ctx.lf; k++) r->ls[k] = r->lu[r->cl.order[k]];
  PetscCall(PetscLogEventEnd(r->ev.grad, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
