/* The force pass of the contact-SPH schemes (method.md eqs. 12-17), shared by planar and
   axisymmetric geometry: the geometry enters only through V, r, beta in the pair records and
   the pair factor K. Each pair within the kernel support is visited once (src/neighbours/walk.h)
   and updates both particles; accumulators of ghosts are discarded.

   Sign conventions: e = e_ab = (x_a - x_b)/|x_a - x_b| points from b to a; contact states are
   projected on n (e_ba = -e, or L_ab^-1 e_ba with the correction), l = a, r = b;
   W' = dW/dq < 0, so c_a = V_b K_a W'/h_ab < 0. docs/method-notes.md derives every line. */
#include <csph/sim.h>
#include <string.h>
#include "../neighbours/walk.h"

typedef struct {
  const CsphPart  *ps;
  const CsphGrad  *gs;
  CsphAcc         *acc;
  CsphKernelType   kt;
  PetscReal        sigma;
  CsphPairFactorFn K;
  CsphRiemannFn    rs;
  CsphLimiterFn    lim;
  PetscBool        shock;   /* two-shock impedance (CsphShockImpedance) */
  PetscReal        shock_s[CSPH_MAX_MATERIALS]; /* its slope s per material */
  const PetscInt  *msrc;    /* mirror ghost -> its source (indices >= nreal) */
  PetscInt         nreal;   /* owned + halo records; mirror ghosts follow */
  PetscReal        qpeak;   /* q of the largest |W'| */
  /* floor of the contact pressure, -p_inf of the material (0 for a gas): in a strong rarefaction
     the acoustic P* goes negative, a tension a gas cannot carry, whose work drives e below 0 */
  PetscReal        pfloor[CSPH_MAX_MATERIALS];
} ForceCtx;

static inline PetscReal GradW(const ForceCtx *ctx, PetscReal d, PetscReal hab)
{
  const PetscReal q  = d / hab;
  const PetscReal dw = CsphKerneldWq(ctx->kt, q);
  return ctx->sigma * dw / (hab * hab * hab); /* W'_ab / h_ab */
}

/* W'/h for the pair of a particle with its own mirror image (axis or wall). The bell-shaped
   kernel's W' vanishes at q = 0, so the image's push and the compression it causes would fade
   just as a particle closes on the wall, and a particle driven at the axis collapses onto r = 0
   (Noh, axis inflow). Below the q of the largest |W'| this pair's |W'| grows as q_peak/q: the
   coupling to the image then scales like that of a finite-volume cell to its wall face,
   1/(distance to the wall), continuous at q_peak, and the wall's push diverges as the particle
   closes on it (the work to reach it, the integral of dr/r, is unbounded). Holding |W'| at its
   peak instead (Thomas & Couchman 1992) still let the Mach 77 axis inflow reach r = 1e-13.
   Other pairs, and every lattice the scheme is tested on, keep the plain W' (the first square
   row sits at q = 0.83 from its image: r = dx/2, h = 1.2 dx). docs/method-notes.md 4. */
static inline PetscBool SelfImage(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b)
{
  return (PetscBool)((b->src >= ctx->nreal && ctx->msrc[b->src] == a->src) || (a->src >= ctx->nreal && ctx->msrc[a->src] == b->src));
}
static inline PetscReal GradWPair(const ForceCtx *ctx, PetscBool self, PetscReal d, PetscReal hab)
{
  const PetscReal q = d / hab;
  if (self && q < ctx->qpeak) return ctx->sigma * CsphKerneldWq(ctx->kt, ctx->qpeak) * (ctx->qpeak / q) / (hab * hab * hab);
  return GradW(ctx, d, hab);
}

/* K_a mixes the scheme's pair factor and the near-axis scheme with weight beta_a. */
static inline void PairFactors(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, PetscReal gw, PetscReal *ca, PetscReal *cb)
{
  const PetscReal Ka = (1.0 - a->beta) * ctx->K(a->r, b->r) + a->beta * 2.0 / b->r;
  const PetscReal Kb = (1.0 - b->beta) * ctx->K(b->r, a->r) + b->beta * 2.0 / a->r;
  *ca                = b->V * Ka * gw;
  *cb                = a->V * Kb * gw;
}

/* The contact solution (P*, U*) of the projected states l, r with densities rhol, rhor; the
   shock impedance first if asked for; P* floored at -p_inf. */
static inline void Solve(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, PetscReal rhol, PetscReal rhor, CsphContactState *l, CsphContactState *r, PetscReal *Ps, PetscReal *Us)
{
  if (ctx->shock) CsphShockImpedance(l, r, rhol, rhor, ctx->shock_s[a->mat], ctx->shock_s[b->mat]);
  if (ctx->rs) ctx->rs(l, r, Ps, Us);
  else CsphRiemannAcoustic(l, r, Ps, Us);
  *Ps = PetscMax(*Ps, PetscMax(ctx->pfloor[a->mat], ctx->pfloor[b->mat]));
}

/* First order (eqs. 12-14): particle values are the contact states. */
static inline void PairFirstOrder(PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, PetscReal hab, void *vctx)
{
  const ForceCtx  *ctx = (const ForceCtx *)vctx;
  const CsphPart  *a = &ctx->ps[i], *b = &ctx->ps[j];
  CsphAcc         *fa = &ctx->acc[i], *fb = &ctx->acc[j];
  const PetscReal  d = PetscSqrtReal(r2), ex = dx / d, ey = dy / d, gw = GradWPair(ctx, SelfImage(ctx, a, b), d, hab);
  CsphContactState l, r;
  PetscReal        Ps, Us, ca, cb;

  l.P = a->P; l.Z = a->Z; l.U = -(a->u[0] * ex + a->u[1] * ey);
  r.P = b->P; r.Z = b->Z; r.U = -(b->u[0] * ex + b->u[1] * ey);
  Solve(ctx, a, b, a->rho, b->rho, &l, &r, &Ps, &Us);
  PairFactors(ctx, a, b, gw, &ca, &cb);
  const PetscReal ta = ca / a->rho * Ps, tb = cb / b->rho * Ps;
  fa->deps -= ca * (Us - l.U);
  fa->du[0] -= ta * ex; fa->du[1] -= ta * ey;
  fa->dE += ta * Us;
  fb->deps += cb * (Us - r.U);
  fb->du[0] += tb * ex; fb->du[1] += tb * ey;
  fb->dE -= tb * Us;
}

/* Contact solution of the states ql, qr (rho, P, U^x, U^y) projected on n. */
static inline void Contact(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, const PetscReal *ql, const PetscReal *qr, const PetscReal n[2], CsphContactState *l, CsphContactState *r, PetscReal *Ps, PetscReal *Us)
{
  l->P = ql[CSPH_Q_P]; l->U = ql[CSPH_Q_UX] * n[0] + ql[CSPH_Q_UY] * n[1]; l->Z = ql[CSPH_Q_RHO] * a->Z / a->rho;
  r->P = qr[CSPH_Q_P]; r->U = qr[CSPH_Q_UX] * n[0] + qr[CSPH_Q_UY] * n[1]; r->Z = qr[CSPH_Q_RHO] * b->Z / b->rho;
  Solve(ctx, a, b, ql[CSPH_Q_RHO], qr[CSPH_Q_RHO], l, r, Ps, Us);
}

/* MUSCL and/or correction (eqs. 15-17). muscl, kgc are compile-time constants at the call
   sites below, so each variant compiles to its own loop. */
static inline void PairGeneral(PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, PetscReal hab, const ForceCtx *ctx, PetscBool muscl, PetscBool kgc)
{
  const CsphPart *a = &ctx->ps[i], *b = &ctx->ps[j];
  CsphAcc        *fa = &ctx->acc[i], *fb = &ctx->acc[j];
  const PetscBool self = SelfImage(ctx, a, b);
  const PetscReal d = PetscSqrtReal(r2), ex = dx / d, ey = dy / d, gw = GradWPair(ctx, self, d, hab);
  PetscReal       ql[CSPH_NQ] = {a->rho, a->P, a->u[0], a->u[1]}, qr[CSPH_NQ] = {b->rho, b->P, b->u[0], b->u[1]};
  PetscReal       n[2] = {-ex, -ey}, ca, cb, Ps, Us;

  /* no reconstruction across a material interface: the two sides' states belong to different
     equations of state (multi-material Godunov practice); such pairs stay first order. Nor for
     a particle and its own mirror image: that pair is the wall's Riemann problem, and by the
     mirror symmetry the reconstructed normal velocities meet at 0 on the wall, which would take
     away the wall's reaction (Noh: the particle at the axis is not stopped, overheats and throws
     out its neighbour); the first-order pair is the reflecting-wall Godunov condition */
  if (muscl && a->mat == b->mat && !self) {
    /* limited states at the pair midpoint: q_l = q_a + lim(grad q_a . (x_b - x_a), q_b - q_a)/2 */
    const CsphGrad *ga = &ctx->gs[i], *gb = &ctx->gs[j];
    PetscReal       l2[CSPH_NQ], r2s[CSPH_NQ];
    for (int k = 0; k < CSPH_NQ; k++) {
      const PetscReal D  = qr[k] - ql[k];
      PetscReal       dl = 0.5 * ctx->lim(-(ga->g[k][0] * dx + ga->g[k][1] * dy), D);
      PetscReal       dr = 0.5 * ctx->lim(-(gb->g[k][0] * dx + gb->g[k][1] * dy), D);
      /* each limited half-increment may reach up to the other particle's value, so together they
         can cross and reverse the pair's jump (seen at the foot of the Sedov shock: a cold
         particle reconstructed to P = 0.2, its hot neighbour to 0.008; the contact then expands
         the cold particle it compresses and drives e < 0). Scaled back so the two states meet at
         most: for a linear field dl = dr = D/2 and nothing changes. */
      if (PetscAbsReal(dl + dr) > PetscAbsReal(D)) {
        const PetscReal f = D / (dl + dr);
        dl *= f;
        dr *= f;
      }
      /* pressure: each reconstructed P within [P/2, 2P] of its particle's own (P + p_inf for a
         stiffened gas). MUSCL is a second-order correction of smooth fields, where half a pair
         distance never changes P by a factor 2; at a strong jump the SPH gradient of the
         particle on the low side is set by the other side, and unbounded it hands that particle
         the other side's pressure, whose work it cannot pay (LeBlanc: the first particle of
         the 1e-3 gas reconstructed to 3e8 times its pressure, thrown out and e < 0 at step 2).
         Measured alternatives (docs/method-notes.md 7b): bounding the density as well breaks
         Sedov; no bound breaks LeBlanc. */
      if (k == CSPH_Q_P) {
        const PetscReal pa = ql[k] - ctx->pfloor[a->mat], pb = qr[k] - ctx->pfloor[a->mat];
        dl = PetscMax(PetscMin(dl, pa), -0.5 * pa);
        dr = PetscMin(PetscMax(dr, -pb), 0.5 * pb);
      }
      l2[k]  = ql[k] + dl;
      r2s[k] = qr[k] - dr;
    }
    /* positivity: a pair whose reconstructed density or pressure is not positive stays first order */
    if (l2[CSPH_Q_RHO] > 0 && r2s[CSPH_Q_RHO] > 0 && l2[CSPH_Q_P] > 0 && r2s[CSPH_Q_P] > 0)
      for (int k = 0; k < CSPH_NQ; k++) { ql[k] = l2[k]; qr[k] = r2s[k]; }
  }
  if (kgc) {
    /* symmetric L_ab^-1 = (L_a^-1 + L_b^-1)/2 keeps the pair force antisymmetric */
    const PetscReal *La = ctx->gs[i].Li, *Lb = ctx->gs[j].Li;
    const PetscReal  L0 = 0.5 * (La[0] + Lb[0]), L1 = 0.5 * (La[1] + Lb[1]), L2 = 0.5 * (La[2] + Lb[2]);
    n[0] = -(L0 * ex + L1 * ey);
    n[1] = -(L1 * ex + L2 * ey);
  }
  CsphContactState l, r;
  Contact(ctx, a, b, ql, qr, n, &l, &r, &Ps, &Us);
  PairFactors(ctx, a, b, gw, &ca, &cb);
  /* momentum and energy (eqs. 16-17): exact pair exchange of P~* along n and P~* U~* */
  const PetscReal ta = ca / a->rho * Ps, tb = cb / b->rho * Ps;
  fa->du[0] += ta * n[0]; fa->du[1] += ta * n[1];
  fa->dE += ta * Us;
  fb->du[0] -= tb * n[0]; fb->du[1] -= tb * n[1];
  fb->dE -= tb * Us;
  if (kgc) {
    /* strain (eq. 15): each side projects with its own L^-1 */
    const PetscReal *La = ctx->gs[i].Li, *Lb = ctx->gs[j].Li;
    const PetscReal  Zl = l.Z, Zr = r.Z; /* the impedances the contact solution used */
    const PetscReal  na[2] = {-(La[0] * ex + La[1] * ey), -(La[1] * ex + La[2] * ey)};
    const PetscReal  nb[2] = {Lb[0] * ex + Lb[1] * ey, Lb[1] * ex + Lb[2] * ey};
    const PetscReal  ula = ql[CSPH_Q_UX] * na[0] + ql[CSPH_Q_UY] * na[1], ura = qr[CSPH_Q_UX] * na[0] + qr[CSPH_Q_UY] * na[1];
    const PetscReal  ulb = qr[CSPH_Q_UX] * nb[0] + qr[CSPH_Q_UY] * nb[1], urb = ql[CSPH_Q_UX] * nb[0] + ql[CSPH_Q_UY] * nb[1];
    const PetscReal  Ua = CsphContactVelocity(ula, Zl, l.P, ura, Zr, r.P), Ub = CsphContactVelocity(ulb, Zr, r.P, urb, Zl, l.P);
    fa->deps -= ca * (Ua - (a->u[0] * na[0] + a->u[1] * na[1]));
    fb->deps -= cb * (Ub - (b->u[0] * nb[0] + b->u[1] * nb[1]));
  } else {
    fa->deps -= ca * (Us - (a->u[0] * n[0] + a->u[1] * n[1]));
    fb->deps += cb * (Us - (b->u[0] * n[0] + b->u[1] * n[1]));
  }
}

static inline void PairMuscl(PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, PetscReal hab, void *c) { PairGeneral(i, j, dx, dy, r2, hab, (const ForceCtx *)c, PETSC_TRUE, PETSC_FALSE); }
static inline void PairKgc(PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, PetscReal hab, void *c) { PairGeneral(i, j, dx, dy, r2, hab, (const ForceCtx *)c, PETSC_FALSE, PETSC_TRUE); }
static inline void PairMusclKgc(PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, PetscReal hab, void *c) { PairGeneral(i, j, dx, dy, r2, hab, (const ForceCtx *)c, PETSC_TRUE, PETSC_TRUE); }

/* Cell lists over owned + halo + mirror records, and the cell-sorted copy the passes walk. */
PetscErrorCode CsphSortParticles(CsphSim *sim)
{
  CsphWork *w = &sim->w;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_neigh, 0, 0, 0, 0));
  PetscCall(CsphCellListBuild(&w->cl, w->nall, &w->pu[0].x[0], (PetscInt)(sizeof(CsphPart) / sizeof(PetscReal)), sim->kernel.support * w->hmax, w->key));
  for (PetscInt k = 0; k < w->nall; k++) w->ps[k] = w->pu[w->cl.order[k]];
  PetscCall(PetscLogEventEnd(sim->ev_neigh, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphPairLoop(CsphSim *sim)
{
  CsphWork *w = &sim->w;
  ForceCtx  ctx;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_pairs, 0, 0, 0, 0));
  PetscCall(PetscArrayzero(w->acc, w->nall));
  ctx.ps = w->ps; ctx.gs = w->gs; ctx.acc = w->acc; ctx.kt = sim->kernel.type; ctx.sigma = sim->kernel.sigma;
  ctx.K = sim->pair.K; ctx.lim = sim->limiter.f;
  ctx.msrc = w->msrc; ctx.nreal = w->nown + w->nhalo; ctx.qpeak = CsphKernelQPeak(sim->kernel.type);
  ctx.shock = sim->riemann.shock;
  for (PetscInt m = 0; m < sim->scene.nmat; m++) {
    ctx.pfloor[m]  = -sim->scene.mat[m].pinf;
    ctx.shock_s[m] = sim->shock_s > 0 ? sim->shock_s : 0.5 * (sim->scene.mat[m].gamma + 1.0);
  }
  /* the acoustic solver is inlined; other registered solvers go through their pointer */
  ctx.rs = (!strcmp(sim->riemann.name, "acoustic") || !strcmp(sim->riemann.name, "shock")) ? NULL : sim->riemann.solve;
  if (sim->reconstruction == CSPH_RECON_MUSCL && sim->correction == CSPH_CORR_KGC) CsphCellWalk(&w->cl, w->ps, w->nown, PairMusclKgc, &ctx);
  else if (sim->reconstruction == CSPH_RECON_MUSCL) CsphCellWalk(&w->cl, w->ps, w->nown, PairMuscl, &ctx);
  else if (sim->correction == CSPH_CORR_KGC) CsphCellWalk(&w->cl, w->ps, w->nown, PairKgc, &ctx);
  else CsphCellWalk(&w->cl, w->ps, w->nown, PairFirstOrder, &ctx);
  PetscCall(PetscLogEventEnd(sim->ev_pairs, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
