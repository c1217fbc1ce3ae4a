/* The pair loop of the contact-SPH schemes (method.md eqs. 12-14), shared by planar and
   axisymmetric geometry: the geometry enters only through V, r, beta in the pair records and
   through the pair factor K. Each pair within the kernel support is visited once (half stencil
   over the cell list) and updates both particles; accumulators of ghosts are discarded.

   Sign conventions: e = e_ab = (x_a - x_b)/|x_a - x_b| points from b to a; contact states are
   projected on e_ba = -e (l = a, r = b); W' = dW/dq < 0, so c_a < 0. */
#include <csph/sim.h>
#include <string.h>

/* Contributions of pair (a, b) to both accumulators. K_a mixes the conservative pair factor and
   the near-axis scheme with weight beta_a (docs/method-notes.md). */
static inline void PairInteract(const CsphPart *a, const CsphPart *b, PetscReal dx, PetscReal dy, PetscReal d, PetscReal gw, CsphPairFactorFn K, CsphRiemannFn rs, CsphAcc *fa, CsphAcc *fb)
{
  const PetscReal  ex = dx / d, ey = dy / d;
  CsphContactState l, r;
  PetscReal        Ps, Us;

  l.P = a->P; l.Z = a->Z; l.U = -(a->u[0] * ex + a->u[1] * ey);
  r.P = b->P; r.Z = b->Z; r.U = -(b->u[0] * ex + b->u[1] * ey);
  if (rs) rs(&l, &r, &Ps, &Us);
  else CsphRiemannAcoustic(&l, &r, &Ps, &Us);

  {
    const PetscReal Ka = (1.0 - a->beta) * K(a->r, b->r) + a->beta * 2.0 / b->r;
    const PetscReal ca = b->V * Ka * gw, ta = ca / a->rho * Ps;
    fa->deps -= ca * (Us - l.U);
    fa->du[0] -= ta * ex;
    fa->du[1] -= ta * ey;
    fa->dE += ta * Us;
  }
  {
    const PetscReal Kb = (1.0 - b->beta) * K(b->r, a->r) + b->beta * 2.0 / a->r;
    const PetscReal cb = a->V * Kb * gw, tb = cb / b->rho * Ps;
    fb->deps += cb * (Us - r.U);
    fb->du[0] += tb * ex;
    fb->du[1] += tb * ey;
    fb->dE -= tb * Us;
  }
}

/* One cell pair (or one cell with itself when self is true). Instantiated per kernel so the
   kernel derivative inlines. */
static inline void CellPairs(const CsphPart *ps, CsphAcc *acc, PetscInt i0, PetscInt i1, PetscInt j0, PetscInt j1, PetscBool self, PetscInt nown, CsphKernelType kt, PetscReal sigma, CsphPairFactorFn K, CsphRiemannFn rs)
{
  for (PetscInt i = i0; i < i1; i++) {
    const CsphPart *a     = &ps[i];
    const PetscBool aghost = a->src >= nown;
    for (PetscInt j = self ? i + 1 : j0; j < j1; j++) {
      const CsphPart *b  = &ps[j];
      const PetscReal dx = a->x[0] - b->x[0], dy = a->x[1] - b->x[1];
      const PetscReal r2 = dx * dx + dy * dy, hab = 0.5 * (a->h + b->h);
      if (r2 >= 4.0 * hab * hab || r2 == 0.0) continue;
      if (aghost && b->src >= nown) continue;
      const PetscReal d = PetscSqrtReal(r2), q = d / hab;
      const PetscReal dw = kt == CSPH_KERNEL_CUBIC ? CsphCubicdW(q) : CsphWendland2dW(q);
      const PetscReal gw = sigma * dw / (hab * hab * hab);
      PairInteract(a, b, dx, dy, d, gw, K, rs, &acc[i], &acc[j]);
    }
  }
}

static void PairLoopKernel(const CsphCellList *cl, const CsphPart *ps, CsphAcc *acc, PetscInt nown, CsphKernelType kt, PetscReal sigma, CsphPairFactorFn K, CsphRiemannFn rs)
{
  const PetscInt nx = cl->nc[0], ny = cl->nc[1];
  /* half stencil: self, east, north-west, north, north-east */
  static const PetscInt off[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (PetscInt cy = 0; cy < ny; cy++) {
    for (PetscInt cx = 0; cx < nx; cx++) {
      const PetscInt c = cy * nx + cx, i0 = cl->start[c], i1 = cl->start[c + 1];
      if (i0 == i1) continue;
      CellPairs(ps, acc, i0, i1, 0, i1, PETSC_TRUE, nown, kt, sigma, K, rs);
      for (int k = 0; k < 4; k++) {
        const PetscInt jx = cx + off[k][0], jy = cy + off[k][1];
        if (jx < 0 || jx >= nx || jy >= ny) continue;
        const PetscInt cn = jy * nx + jx;
        CellPairs(ps, acc, i0, i1, cl->start[cn], cl->start[cn + 1], PETSC_FALSE, nown, kt, sigma, K, rs);
      }
    }
  }
}

PetscErrorCode CsphPairLoop(CsphSim *sim)
{
  CsphWork     *w  = &sim->w;
  CsphCellList *cl = &w->cl;
  /* the acoustic solver is inlined; other registered solvers go through their pointer */
  CsphRiemannFn rs = sim->riemann.solve == NULL || !strcmp(sim->riemann.name, "acoustic") ? NULL : sim->riemann.solve;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_neigh, 0, 0, 0, 0));
  PetscCall(CsphCellListBuild(cl, w->nall, &w->pu[0].x[0], (PetscInt)(sizeof(CsphPart) / sizeof(PetscReal)), sim->kernel.support * w->hmax, w->key));
  for (PetscInt k = 0; k < w->nall; k++) w->ps[k] = w->pu[cl->order[k]];
  PetscCall(PetscArrayzero(w->acc, w->nall));
  PetscCall(PetscLogEventEnd(sim->ev_neigh, 0, 0, 0, 0));

  PetscCall(PetscLogEventBegin(sim->ev_pairs, 0, 0, 0, 0));
  if (sim->kernel.type == CSPH_KERNEL_CUBIC) PairLoopKernel(cl, w->ps, w->acc, w->nown, CSPH_KERNEL_CUBIC, sim->kernel.sigma, sim->pair.K, rs);
  else PairLoopKernel(cl, w->ps, w->acc, w->nown, CSPH_KERNEL_WENDLAND2, sim->kernel.sigma, sim->pair.K, rs);
  PetscCall(PetscLogEventEnd(sim->ev_pairs, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
