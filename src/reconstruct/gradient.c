/* The gradient pass of MUSCL / kernel-gradient correction: L_a and the corrected gradients of
   rho, P, U for owned particles (one pair walk), then to the halo (PetscSF) and to mirror
   ghosts (reflected), so the force pass finds them for every particle it meets. */
#include <csph/sim.h>
#include "../neighbours/walk.h"

typedef struct {
  const CsphPart *ps;
  CsphGrad       *g; /* raw sums: Li holds L, g the uncorrected sums */
  CsphKernelType  kt;
  PetscReal       sigma;
} GradCtx;

static inline void PairGrad(PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, PetscReal hab, void *vctx)
{
  GradCtx        *ctx = (GradCtx *)vctx;
  const CsphPart *a = &ctx->ps[i], *b = &ctx->ps[j];
  const PetscReal d = PetscSqrtReal(r2), q = d / hab;
  const PetscReal dw = CsphKerneldWq(ctx->kt, q);
  const PetscReal gw = ctx->sigma * dw / (hab * hab * hab * d); /* grad_a W = gw (dx, dy) */
  const PetscReal gx = gw * dx, gy = gw * dy;
  const PetscReal Sa = a->V / a->r, Sb = b->V / b->r;
  /* (x_b - x_a) = -(dx, dy); L += S grad W (x) (x_b - x_a); both particles get the same form */
  const PetscReal lxx = -gx * dx, lxy = -gx * dy, lyy = -gy * dy;
  const PetscReal dq[CSPH_NQ] = {b->rho - a->rho, b->P - a->P, b->u[0] - a->u[0], b->u[1] - a->u[1]};
  CsphGrad       *ga = &ctx->g[i], *gb = &ctx->g[j];
  ga->Li[0] += Sb * lxx; ga->Li[1] += Sb * lxy; ga->Li[2] += Sb * lyy;
  gb->Li[0] += Sa * lxx; gb->Li[1] += Sa * lxy; gb->Li[2] += Sa * lyy;
  for (int k = 0; k < CSPH_NQ; k++) {
    ga->g[k][0] += Sb * dq[k] * gx; ga->g[k][1] += Sb * dq[k] * gy;
    gb->g[k][0] += Sa * dq[k] * gx; gb->g[k][1] += Sa * dq[k] * gy;
  }
}

/* Mirror image of a gradient record across dimension k: L^-1 -> R L^-1 R, scalar gradients
   -> R g, velocity gradients G_ij = dU_i/dx_j -> R G R (R = diag with -1 at k). */
static void Reflect(CsphGrad *g, PetscInt k)
{
  g->Li[1] = -g->Li[1];
  g->g[CSPH_Q_RHO][k] = -g->g[CSPH_Q_RHO][k];
  g->g[CSPH_Q_P][k]   = -g->g[CSPH_Q_P][k];
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      if ((i == k) != (j == k)) g->g[CSPH_Q_UX + i][j] = -g->g[CSPH_Q_UX + i][j];
}

PetscErrorCode CsphGradients(CsphSim *sim)
{
  CsphWork *w = &sim->w;
  CsphHalo *h = &sim->halo;
  GradCtx   ctx;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_grad, 0, 0, 0, 0));
  if (w->gcap < w->cap) {
    PetscCall(PetscFree(w->gu));
    PetscCall(PetscFree(w->gs));
    w->gcap = w->cap;
    PetscCall(PetscMalloc1(w->gcap, &w->gu));
    PetscCall(PetscMalloc1(w->gcap, &w->gs));
  }
  PetscCall(PetscArrayzero(w->gs, w->nall));
  ctx.ps = w->ps; ctx.g = w->gs; ctx.kt = sim->kernel.type; ctx.sigma = sim->kernel.sigma;
  CsphCellWalk(&w->cl, w->ps, w->nown, PairGrad, &ctx);
  /* owned: invert L (guarded), correct the gradients, store by particle index */
  for (PetscInt k = 0; k < w->nall; k++) {
    const PetscInt i = w->ps[k].src;
    if (i >= w->nown) continue;
    CsphGrad *raw = &w->gs[k], *out = &w->gu[i];
    PetscReal Li[3];
    CsphSymInverseClamped(raw->Li, sim->kgc_eig_min, Li);
    for (int c = 0; c < 3; c++) out->Li[c] = Li[c];
    for (int q = 0; q < CSPH_NQ; q++) {
      out->g[q][0] = Li[0] * raw->g[q][0] + Li[1] * raw->g[q][1];
      out->g[q][1] = Li[1] * raw->g[q][0] + Li[2] * raw->g[q][1];
    }
  }
  /* halo, then mirrors (in creation order, so a corner ghost follows its source) */
  if (h->grad_type == MPI_DATATYPE_NULL) {
    PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)(sizeof(CsphGrad) / sizeof(PetscReal)), MPIU_REAL, &h->grad_type));
    PetscCallMPI(MPI_Type_commit(&h->grad_type));
  }
  PetscCall(PetscLogEventBegin(sim->ev_halo, 0, 0, 0, 0));
  PetscCall(PetscSFBcastBegin(h->sf, h->grad_type, w->gu, w->gu + w->nown, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(h->sf, h->grad_type, w->gu, w->gu + w->nown, MPI_REPLACE));
  PetscCall(PetscLogEventEnd(sim->ev_halo, 0, 0, 0, 0));
  for (PetscInt m = w->nown + w->nhalo; m < w->nall; m++) {
    w->gu[m] = w->gu[w->msrc[m]];
    Reflect(&w->gu[m], w->mdim[m]);
  }
  for (PetscInt k = 0; k < w->nall; k++) w->gs[k] = w->gu[w->cl.order[k]];
  PetscCall(PetscLogEventEnd(sim->ev_grad, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
