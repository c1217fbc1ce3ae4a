/* The right-hand side of the particle ODE system (include/csph/rhs.h). */
#include <csph/rhs.h>
#include "../neighbours/walk.h"
#include <csph/stress.h>

/* The kernel sum of the square (3-D: cubic) lattice of unit spacing at h = eta: what s is on the lattices
   the scenes start from when the volumes tile exactly (0.99976 for the cubic kernel at eta = 1.2,
   1.00095 at 1.35; docs/method-notes.md 7e) */
static PetscReal LatticeSum(const CsphKernel *k, PetscReal eta)
{
  const int n = (int)PetscCeilReal(2.0 * eta) + 1;
  PetscReal s = 0.0;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
#if CSPH_DIM == 3
      for (int l = -n; l <= n; l++) s += CsphKernelW(k, PetscSqrtReal((PetscReal)(i * i + j * j + l * l)) / eta, eta);
#else
      s += CsphKernelW(k, PetscSqrtReal((PetscReal)(i * i + j * j)) / eta, eta);
#endif
  return s;
}

PetscErrorCode CsphRHSCreate(MPI_Comm comm, const CsphPhysics *ph, const CsphDomain *dom, const CsphStateLayout *L,
                             CsphHalo *halo, CsphRHS *r)
{
  static PetscBool     registered = PETSC_FALSE;
  static CsphRHSEvents ev;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(r, sizeof(*r)));
  if (!registered) { /* once per process, however many simulations it makes */
    PetscClassId cid;
    PetscCall(PetscClassIdRegister("csph RHS", &cid));
    PetscCall(PetscLogEventRegister("csphRHS", cid, &ev.rhs));
    PetscCall(PetscLogEventRegister("csphHalo", cid, &ev.halo));
    PetscCall(PetscLogEventRegister("csphDerive", cid, &ev.derive));
    PetscCall(PetscLogEventRegister("csphNeighbours", cid, &ev.neigh));
    PetscCall(PetscLogEventRegister("csphGradients", cid, &ev.grad));
    PetscCall(PetscLogEventRegister("csphPairs", cid, &ev.pairs));
    registered = PETSC_TRUE;
  }
  r->comm = comm;
  r->ph   = ph;
  r->dom  = dom;
  r->L    = L;
  r->halo = halo;
  r->ev   = ev;
  r->sl   = LatticeSum(&ph->kernel, ph->eta);
  for (int q = 0; q < CSPH_SL_N && ph->h_stretch > 1.0; q++)
    r->slt[q] = LatticeSum(&ph->kernel, ph->eta * (1.0 + (ph->h_stretch - 1.0) * q / (CSPH_SL_N - 1)));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphRHSDestroy(CsphRHS *r)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(r->st));
  PetscCall(CsphConstantsDestroy(&r->k));
  PetscCall(CsphViewDestroy(&r->view));
  PetscCall(CsphRecordsDestroy(&r->rec));
  PetscCall(PetscFree2(r->ps, r->acc));
  PetscCall(PetscFree2(r->gu, r->gs));
  PetscCall(PetscFree5(r->su, r->ss, r->sacc, r->sgu, r->sgs));
  PetscCall(PetscFree2(r->au, r->as));
  PetscCall(PetscFree2(r->lu, r->ls));
  PetscCall(CsphCellListDestroy(&r->cl));
  r->cap = 0;
  PetscFunctionReturn(0);
}

/* Arrays for n owned + halo particles, and for nall records with mirror ghosts. */
static PetscErrorCode Reserve(CsphRHS *r, PetscInt n, PetscInt nall)
{
  PetscFunctionBegin;
  if (n > r->view.cap || !r->st) {
    PetscCall(CsphViewReserve(&r->view, n, PETSC_FALSE));
    PetscCall(PetscFree(r->st));
    PetscCall(PetscMalloc1((size_t)r->view.cap * r->L->bs, &r->st));
  }
  PetscCall(CsphRecordsReserve(&r->rec, nall));
  if (nall > r->cap) {
    PetscCall(PetscFree2(r->ps, r->acc));
    PetscCall(PetscFree2(r->gu, r->gs));
    r->cap = r->rec.cap;
    PetscCall(PetscMalloc2(r->cap, &r->ps, r->cap, &r->acc));
    PetscCall(PetscMalloc2(r->cap, &r->gu, r->cap, &r->gs));
    PetscCall(PetscFree5(r->su, r->ss, r->sacc, r->sgu, r->sgs));
    if (r->L->nstress > 0)
      PetscCall(PetscMalloc5(r->cap, &r->su, r->cap, &r->ss, r->cap, &r->sacc, r->cap, &r->sgu, r->cap, &r->sgs));
    PetscCall(PetscFree2(r->au, r->as));
    PetscCall(PetscFree2(r->lu, r->ls));
    if (r->ph->h_aniso > 1.0) PetscCall(PetscMalloc2(r->cap, &r->au, r->cap, &r->as));
    if (r->ph->h_aniso > 1.0 && r->ph->aniso_form == CSPH_ANISO_GRADIENT)
      PetscCall(PetscMalloc2(r->cap, &r->lu, r->cap, &r->ls));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphFailureAgree(MPI_Comm comm, const CsphStateLayout *L, PetscInt bad, const PetscReal *st,
                                const CsphView *v, const PetscInt *id, PetscReal t, const char *what, CsphFailure *f,
                                PetscBool *any)
{
  PetscInt  mine = bad >= 0 ? id[bad] : PETSC_MAX_INT, gid;
  PetscReal buf[2 * CSPH_DIM + 4];

  PetscFunctionBegin;
  PetscCall(MPIU_Allreduce(&mine, &gid, 1, MPIU_INT, MPI_MIN, comm));
  *any = (PetscBool)(gid != PETSC_MAX_INT);
  if (!*any) PetscFunctionReturn(0);
  PetscCall(PetscArrayzero(buf, 2 * CSPH_DIM + 4));
  if (bad >= 0 && mine == gid) {
    const PetscReal *s   = &st[bad * L->bs];
    PetscReal        sum = 0.0;
    for (PetscInt k = 0; k < L->bs; k++) sum += s[k];
    for (int d = 0; d < CSPH_DIM; d++) {
      buf[d]            = s[L->x + d];
      buf[CSPH_DIM + d] = s[L->u + d];
    }
    buf[2 * CSPH_DIM]     = v->rho[bad];
    buf[2 * CSPH_DIM + 1] = v->e[bad];
    buf[2 * CSPH_DIM + 2] = v->P[bad];
    buf[2 * CSPH_DIM + 3] = !(v->rho[bad] > 0) ? 1 : (v->c[bad] < 0 ? 2 : (PetscIsInfOrNanReal(sum) ? 3 : 4));
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, buf, 2 * CSPH_DIM + 4, MPIU_REAL, MPIU_SUM, comm));
  f->set = PETSC_TRUE;
  f->id  = gid;
  f->t   = t;
  for (int d = 0; d < CSPH_DIM; d++) {
    f->x[d] = buf[d];
    f->u[d] = buf[CSPH_DIM + d];
  }
  f->rho = buf[2 * CSPH_DIM];
  f->e   = buf[2 * CSPH_DIM + 1];
  f->P   = buf[2 * CSPH_DIM + 2];
  if (what) PetscCall(PetscStrncpy(f->what, what, sizeof(f->what)));
  else {
    static const char *why[] = {"", "non-positive density", "negative squared sound speed (internal energy too low)",
                                "non-finite state", "particle on or across the axis"};
    PetscCall(PetscStrncpy(f->what, why[(int)buf[2 * CSPH_DIM + 3]], sizeof(f->what)));
  }
  PetscFunctionReturn(0);
}

/* Every pair of owned and halo particles within the support must have been in reach of the halo
   when it was built. The halo sends a particle only as far as its own allowance and the receiving
   cell's (include/csph/halo.h), so each particle must stay within its own: support h/2 + |x - x0|
   <= allow, the one that overruns it most names a failure. That also bounds every pair by the
   coarse cells' width (2 allow(h_max) at the build), so no second check is needed. Only where
   there is a halo (other ranks, periodic sides). Also agrees on h_max (one reduction). */
static PetscErrorCode HaloReach(CsphRHS *r, PetscInt n, const PetscReal *X, PetscReal hmax, PetscBool *ok,
                                PetscInt *worst)
{
  const CsphStateLayout *L    = r->L;
  const PetscReal        sup  = r->ph->kernel.support;
  PetscReal              v[2] = {hmax, -PETSC_MAX_REAL};
  PetscMPIInt            size;
  PetscBool              halo = PETSC_FALSE;

  PetscFunctionBegin;
  *worst = -1;
  PetscCallMPI(MPI_Comm_size(r->comm, &size));
  for (int d = 0; d < CSPH_DIM; d++) halo = (PetscBool)(halo || size > 1 || CsphDomainPeriodic(r->dom, d));
  for (PetscInt i = 0; i < n && halo; i++) {
    PetscReal dx[CSPH_DIM] = {0};
    if (r->x0)
      for (int d = 0; d < CSPH_DIM; d++) dx[d] = X[i * L->bs + L->x + d] - r->x0[i * L->bs + L->x + d];
    const PetscReal q = (0.5 * sup * r->rec.p[i].h + PetscSqrtReal(CsphDot(dx, dx))) / r->halo->allow[i] - 1.0;
    if (q > v[1]) {
      v[1]   = q;
      *worst = i;
    }
  }
  const PetscReal mine = v[1];
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, v, 2, MPIU_REAL, MPIU_MAX, r->comm));
  if (mine < v[1]) *worst = -1;
  r->hmax = v[0];
  *ok     = (PetscBool)(v[1] <= 0.0);
  PetscFunctionReturn(0);
}

/* Stress and shear impedance of every record: owned and halo from their state rows, a mirror
   ghost from its source reflected like a symmetric tensor (a no-slip wall's ghost keeps it: its
   tangential traction then equals its source's, and with the reversed tangential velocity the
   shear contact stops the motion along the wall); then in the cell order of the records. */
static void SolidRecords(CsphRHS *r)
{
  const CsphStateLayout *L     = r->L;
  const PetscInt         nreal = r->rec.nown + r->rec.nhalo;
  for (PetscInt k = 0; k < r->rec.n; k++) {
    CsphSolidPart *q = &r->su[k];
    if (k < nreal) {
      const PetscReal *S = &r->st[k * L->bs + L->stress];
      for (int c = 0; c < CSPH_NSYM; c++) q->S[c] = S[c];
      q->Zs = PetscSqrtReal(r->view.rho[k] * r->view.G[k]);
    } else {
      *q = r->su[r->rec.msrc[k]];
      if (r->rec.mbc[k] != CSPH_BC_NOSLIP) CsphParityReflect(CSPH_PARITY_SYMTENSOR, r->rec.mdim[k], q->S);
    }
  }
  for (PetscInt k = 0; k < r->rec.n; k++) r->ss[k] = r->su[r->cl.order[k]];
}

/* -csph_h_aniso: the inverse smoothing tensor of every record, a fluid's from its F (the long semi-axis its h), any
   other's isotropic 1/h; a mirror ghost's its source's reflected like a symmetric tensor; then in cell order */
static void AnisoRecords(CsphRHS *r)
{
  const CsphStateLayout *L     = r->L;
  const PetscInt         nreal = r->rec.nown + r->rec.nhalo;
  for (PetscInt k = 0; k < r->rec.n; k++) {
    CsphAnisoPart  *q = &r->au[k];
    const CsphPart *p = &r->rec.p[k];
    if (k >= nreal) {
      *q = r->au[r->rec.msrc[k]];
      CsphParityReflect(CSPH_PARITY_SYMTENSOR, r->rec.mdim[k], q->G);
    } else if (L->stretch >= 0 && !r->ph->mats.strength[p->mat].ops.moduli)
      CsphAnisoG(&r->st[k * L->bs + L->stretch], r->ph->h_aniso, p->h, q->G);
    else
      for (int c = 0; c < CSPH_NSYM; c++) q->G[c] = CsphSymRow(c) == CsphSymCol(c) ? 1.0 / p->h : 0.0;
  }
  for (PetscInt k = 0; k < r->rec.n; k++) r->as[k] = r->au[r->cl.order[k]];
}

/* The background pressure of the near-axis zone's axial force (docs/method-notes.md 4): the option, or
   the lowest pressure of the owned particles of every rank, at least 0 (a minimum: the same on any
   number of ranks). Only an axis with the exchange form uses it. */
static PetscErrorCode Background(CsphRHS *r, PetscInt n)
{
  const CsphPhysics *ph = r->ph;

  PetscFunctionBegin;
  r->pbg = 0.0;
  if (!ph->geom->axis || !ph->scheme.conservative || ph->axis_energy != CSPH_AXIS_ENERGY_EXCHANGE)
    PetscFunctionReturn(0);
  if (ph->axis_background >= 0) {
    r->pbg = ph->axis_background;
    PetscFunctionReturn(0);
  }
  PetscReal pmin = PETSC_MAX_REAL;
  for (PetscInt i = 0; i < n; i++) pmin = PetscMin(pmin, r->view.P[i]);
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &pmin, 1, MPIU_REAL, MPIU_MIN, r->comm));
  r->pbg = PetscMax(pmin, 0.0);
  PetscFunctionReturn(0);
}

/* Halo state, derived quantities, admissibility and halo reach, mirror ghosts and cell lists of
   the state X (owned rows): everything a pass over pairs needs. *ok = PETSC_FALSE (on every rank)
   when the state cannot be evaluated; r->fail says why. */
static PetscErrorCode Prepare(CsphRHS *r, const PetscReal *X, PetscBool *ok)
{
  const CsphStateLayout *L  = r->L;
  const CsphPhysics     *ph = r->ph;
  const PetscInt         n = r->halo->nown, nh = r->halo->nleaf;
  CsphDeriveCtx          dctx;
  PetscReal              hmax;
  PetscInt               bad;
  PetscBool              any, reach = PETSC_TRUE;
  const PetscInt         zero[CSPH_DIM] = {0};

  PetscFunctionBegin;
  PetscCall(Reserve(r, n + nh, n + nh));
  PetscCall(PetscArraycpy(r->st, X, (size_t)n * L->bs));
  PetscCall(PetscLogEventBegin(r->ev.halo, 0, 0, 0, 0));
  PetscCall(CsphHaloState(r->halo, L, X, r->st + (size_t)n * L->bs));
  PetscCall(PetscLogEventEnd(r->ev.halo, 0, 0, 0, 0));
  PetscCall(PetscLogEventBegin(r->ev.derive, 0, 0, 0, 0));
  CsphPhysicsDeriveCtx(ph, L, &dctx);
  dctx.t = r->t;
  CsphDerive(&dctx, n + nh, n, r->st, &r->k, &r->view, r->rec.p, &hmax, &bad);
  r->rec.nown  = n;
  r->rec.nhalo = nh;
  PetscCall(PetscLogEventEnd(r->ev.derive, 0, 0, 0, 0));
  PetscCall(CsphFailureAgree(r->comm, L, bad, r->st, &r->view, r->k.id, r->t, NULL, &r->fail, &any));
  if (!any) {
    PetscInt worst;
    PetscCall(HaloReach(r, n, X, hmax, &reach, &worst));
    if (!reach)
      PetscCall(CsphFailureAgree(r->comm, L, worst, r->st, &r->view, r->k.id, r->t,
                                 "smoothing length or motion outgrew the halo within one step (lower -csph_cfl or "
                                 "cap -csph_h_max)",
                                 &r->fail, &any));
  }
  *ok = (PetscBool)!any;
  if (any) PetscFunctionReturn(0);
  PetscCall(Background(r, n));
  for (PetscInt i = 0; i < n + nh; i++)
    r->rec.key[i] = CsphRecordKey(r->k.id[i], i < n ? CsphImageCode(zero) : r->halo->scode[i - n]);
  PetscCall(CsphAddMirrors(r->dom, ph->geom, L, ph->kernel.support, r->hmax, &r->rec));
  PetscCall(Reserve(r, n + nh, r->rec.n));
  PetscCall(CsphRHSNeighbours(r));
  if (L->nstress > 0) SolidRecords(r);
  if (ph->h_aniso > 1.0) AnisoRecords(r);
  PetscFunctionReturn(0);
}

/* The smoothing length the cells of the pair search are sized for: the largest one, unless a few
   particles (at most 2 %, or 16) have a much larger h than the rest (near vacuum, a blast centre):
   then the h above which that few lie, on a grid of quarter octaves below the largest, and those
   particles are visited apart (CsphCellWalk). Global, from a histogram of the owned particles. */
#define CSPH_HBINS 64
static PetscErrorCode SearchH(CsphRHS *r, PetscReal *href, PetscInt *nlev)
{
  PetscInt64 hist[CSPH_HBINS], total = 0, above = 0;
  PetscInt   k, kmax = 0;

  PetscFunctionBegin;
  PetscCall(PetscArrayzero(hist, CSPH_HBINS));
  for (PetscInt i = 0; i < r->rec.nown; i++) {
    const PetscReal q = 4.0 * PetscLog2Real(r->hmax / r->rec.p[i].h); /* >= 0 */
    hist[PetscMin(CSPH_HBINS - 1, (PetscInt)PetscMax(0.0, q))]++;
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, hist, CSPH_HBINS, MPIU_INT64, MPI_SUM, r->comm));
  for (k = 0; k < CSPH_HBINS; k++) {
    total += hist[k];
    if (hist[k]) kmax = k;
  }
  /* smoothing lengths over more than a factor 4 (a graded lattice, a shocked or expanding gas): one
     grid per factor 2 of h (the last bin holds h below hmax 2^-16: those share the finest level) */
  *nlev = kmax >= 8 ? PetscMin(CSPH_MAX_LEVELS, kmax / 4 + 1) : 1;
  /* the lowest edge hmax 2^(-k/4) above which no more than the few lie, and not all of them (a
     scene of a handful of particles has no "rest" to size the cells for otherwise) */
  for (k = 0; k < CSPH_HBINS - 1 && above + hist[k] <= PetscMax(16, total / 50) && above + hist[k] < total; k++)
    above += hist[k];
  /* within 2^(3/4) of the largest: one grid for all, as if no particle were large */
  *href = k <= 3 ? r->hmax : r->hmax * PetscPowReal(2.0, -0.25 * k);
  PetscFunctionReturn(0);
}

/* Jaumann rate of the deviatoric stress (include/csph/stress.h) from the velocity gradient the
   pairs accumulated, with the hoop strain rate U^r/r of a torus (0 in plane strain and 3-D). */
static void StressRates(CsphRHS *r, const PetscReal *X, PetscReal *F)
{
  const CsphStateLayout *L = r->L;
  const PetscInt         n = r->halo->nown;
  for (PetscInt k = 0; k < r->rec.n; k++) {
    const PetscInt i = r->ps[k].src;
    if (i >= n) continue;
    const PetscReal *x    = &X[i * L->bs];
    const PetscReal  hoop = r->ph->geom->axis ? x[L->u] / r->ps[k].r : 0.0;
    CsphStressRate(r->view.G[i], &x[L->stress], r->sacc[k].gu, hoop, &F[i * L->bs + L->stress]);
  }
}

/* -csph_h_stretch: the deformation gradient F = I + D follows the corrected velocity gradient, dF/dt = (grad U) F
   (in the r-z plane for tori: the lattice's own spacings; the hoop stretch is not a spacing) */
static void StretchRates(CsphRHS *r, const PetscReal *X, PetscReal *F)
{
  const CsphStateLayout *L = r->L;
  for (PetscInt i = 0; i < r->halo->nown; i++) {
    const PetscReal *D  = &X[i * L->bs + L->stretch];
    PetscReal       *dD = &F[i * L->bs + L->stretch];
    for (int a = 0; a < CSPH_DIM; a++)
      for (int b = 0; b < CSPH_DIM; b++) {
        PetscReal s = 0.0;
        for (int c = 0; c < CSPH_DIM; c++) s += r->gu[i].g[CSPH_Q_U + a][c] * (D[c * CSPH_DIM + b] + (c == b));
        dD[a * CSPH_DIM + b] = s;
      }
  }
}

/* How far the evolved density is from the density of the particles' own volume: the kernel sum
   s_a = sum_b S_b W_ab over the particles within the support (itself included, with h_a), S_b =
   V_b / r_b the cross-section (tori) or volume (Cartesian) the evolved density gives particle b.
   If those volumes tile the space, s_a = 1 (to the kernel's quadrature error); where the evolved
   density is 25 % low the volumes are a third too large and s_a = 1.33, across a contact of
   correct densities s stays 1 (unlike a summation density, which smears the jump). The density
   of the particle's own volume is rho_a s_a. A particle whose neighbourhood is lopsided (a free
   surface: |sum_b W_ab S_b (x_b - x_a)| > 0.1 s_a h_a) is marked as not interior; its sum misses
   the outside. */
typedef struct {
  const CsphPart      *ps;
  PetscReal           *n, *m1; /* per sorted record: sum S W, and sum S W (x_b - x_a) */
  CsphKernel           k;
  const CsphAnisoPart *as; /* -csph_h_aniso (NULL: isotropic) */
} OwnCtx;

static void OwnPair(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab, void *vctx)
{
  OwnCtx         *c  = (OwnCtx *)vctx;
  const PetscReal w  = c->as ? CsphAnisoW(&c->k, c->as[i].G, c->as[j].G, dx)
                             : CsphKernelW(&c->k, PetscSqrtReal(r2) / hab, hab);
  const PetscReal wa = w * c->ps[j].V / c->ps[j].r, wb = w * c->ps[i].V / c->ps[i].r; /* S_b W for a, S_a W for b */
  c->n[i] += wa;
  c->n[j] += wb;
  for (int d = 0; d < CSPH_DIM; d++) {
    c->m1[i * CSPH_DIM + d] -= wa * dx[d];
    c->m1[j * CSPH_DIM + d] += wb * dx[d];
  }
}

/* -csph_h_stretch: the lattice's own sum at the particle's h / (eta size), interpolated in the table (the square
   lattice at that h: a stretched lattice whose largest spacing h covers sums as the square one does at the same h) */
static PetscReal StretchedLatticeSum(const CsphRHS *r, const CsphPart *p)
{
  const PetscReal f = p->h / (r->ph->eta * r->ph->geom->size(p->V, p->r));
  const PetscReal x = PetscMin(PetscMax((f - 1.0) / (r->ph->h_stretch - 1.0), 0.0), 1.0) * (CSPH_SL_N - 1);
  const int       q = PetscMin((int)x, CSPH_SL_N - 2);
  return r->slt[q] + (x - q) * (r->slt[q + 1] - r->slt[q]);
}

/* The sums of every owned record (sorted index k): s_k over the lattice's own sum s_L (1 on a lattice that tiles,
   not the kernel's aliasing: +9.5e-4 at eta = 1.35) and whether it is interior */
static PetscErrorCode OwnSums(CsphRHS *r, PetscReal *s, PetscBool *interior)
{
  const PetscInt  n              = r->halo->nown;
  const PetscReal zero[CSPH_DIM] = {0};
  OwnCtx          c;

  PetscFunctionBegin;
  PetscCall(PetscCalloc2(r->rec.n, &c.n, (size_t)r->rec.n * CSPH_DIM, &c.m1));
  c.ps = r->ps;
  c.k  = r->ph->kernel;
  c.as = r->as;
  CsphCellWalk(&r->cl, r->ps, OwnPair, &c);
  for (PetscInt k = 0; k < r->rec.n; k++) {
    const CsphPart *p = &r->ps[k];
    if (p->src >= n) continue;
    s[k] = c.n[k] + p->V / p->r * (c.as ? CsphAnisoW(&c.k, c.as[k].G, c.as[k].G, zero) : CsphKernelW(&c.k, 0.0, p->h));
    interior[k] = (PetscBool)(PetscSqrtReal(CsphDot(&c.m1[k * CSPH_DIM], &c.m1[k * CSPH_DIM])) < 0.1 * s[k] * p->h);
    s[k] /= r->ph->h_stretch > 1.0 ? StretchedLatticeSum(r, p) : r->sl;
  }
  PetscCall(PetscFree2(c.n, c.m1));
  PetscFunctionReturn(0);
}

/* -csph_volume_relax tau (docs/method-notes.md 7e): d eps_a/dt -= ln(s_a/s_L) c_a/(tau h_a) for an interior
   fluid particle, so that the volumes the strain integrates relax toward the ones that tile the space (s_L the
   lattice's own sum, so that a lattice that tiles is left alone) */
static PetscErrorCode VolumeRelax(CsphRHS *r)
{
  PetscReal *s;
  PetscBool *in;

  PetscFunctionBegin;
  PetscCall(PetscMalloc2(r->rec.n, &s, r->rec.n, &in));
  PetscCall(OwnSums(r, s, in));
  for (PetscInt k = 0; k < r->rec.n; k++) {
    const CsphPart *p = &r->ps[k];
    /* fluids only: a solid's compression is small, and its stiff pressure would take the sum's own lattice
       error (the sand compaction's plateau pressure: -1.06 % with the sand relaxed, -0.84 % without) */
    if (p->src < r->halo->nown && in[k] && !r->ph->mats.strength[p->mat].ops.moduli)
      r->acc[k].deps -= PetscLogReal(s[k]) * p->Z / (p->rho * r->ph->volume_relax * p->h);
  }
  PetscCall(PetscFree2(s, in));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphRHSEvaluate(CsphRHS *r, const PetscReal *X, PetscReal *F)
{
  const CsphStateLayout *L  = r->L;
  const CsphPhysics     *ph = r->ph;
  const PetscInt         n  = r->halo->nown;
  PetscBool              ok;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(r->ev.rhs, 0, 0, 0, 0));
  PetscCall(Prepare(r, X, &ok));
  if (!ok) { /* collective: every rank returns F = 0 and the TS rejects the stage */
    PetscCall(PetscArrayzero(F, (size_t)n * L->bs));
    PetscCall(PetscLogEventEnd(r->ev.rhs, 0, 0, 0, 0));
    PetscFunctionReturn(0);
  }
  if (CsphPhysicsGradients(ph)) PetscCall(CsphRHSGradients(r));
  PetscCall(CsphRHSPairs(r));
  if (ph->volume_relax > 0) PetscCall(VolumeRelax(r));
  for (PetscInt k = 0; k < r->rec.n; k++) {
    const PetscInt i = r->ps[k].src;
    if (i >= n) continue;
    PetscReal *f = &F[i * L->bs];
    for (int d = 0; d < CSPH_DIM; d++) {
      f[L->x + d] = r->ps[k].u[d];
      f[L->u + d] = r->acc[k].du[d];
    }
    f[L->eps] = r->acc[k].deps;
    f[L->E]   = r->acc[k].dE;
    for (PetscInt c = L->E + 1; c < L->bs; c++) f[c] = 0.0; /* optional blocks: their physics adds to them */
  }
  if (L->nstress > 0) StressRates(r, X, F);
  if (L->stretch >= 0) StretchRates(r, X, F);
  {
    const CsphSourceCtx sctx = {&ph->scheme, L, (PetscBool)(ph->axis_energy == CSPH_AXIS_ENERGY_EXCHANGE), X};
    ph->geom->sources(&sctx, n, r->rec.p, F);
  }
  /* held: a particle at the h cap weighs in the kernel sums with the volume V_q = s V its h holds
     (CsphDeriveSmoothing): its rates are s times those computed, so that m_a dU_a = g V_q,a V_q,b
     K W' P* stays antisymmetric pair by pair (momentum and energy exact) and its strain gives the
     work P dV it exchanges; at rest in a uniform pressure the hoop term scales with the pair forces */
  if (ph->cap_weight == CSPH_CAP_HELD && ph->h_max < PETSC_MAX_REAL)
    for (PetscInt i = 0; i < n; i++) {
      const CsphPart *p = &r->rec.p[i];
      if (p->h < ph->h_max) continue;
      const PetscReal s = ph->geom->g * p->rho * p->V / r->k.mass[i];
      for (PetscInt c = 0; c < L->bs; c++)
        if (c < L->x || c >= L->x + CSPH_DIM) F[i * L->bs + c] *= s;
      /* ... but for the hoop strain U^r/r: the torus's own volume change, not a kernel sum. Scaled, it
         left a capped particle closing on the axis uncompressed, so its cross-section V/r and with it
         h_u grew, s fell further and the particle went inert onto the axis (the sand tube at 77 us) */
      if (ph->geom->axis) F[i * L->bs + L->eps] += (1.0 - s) * p->u[0] / p->r;
    }
  /* the internal energy from the same pair terms: de = dE - U.dU (the internal form in the energy
     slot, the dual form beside E) */
  if (L->energy == CSPH_ENERGY_INTERNAL)
    for (PetscInt i = 0; i < n; i++) F[i * L->bs + L->E] -= CsphDot(&X[i * L->bs + L->u], &F[i * L->bs + L->u]);
  else if (L->energy == CSPH_ENERGY_DUAL)
    for (PetscInt i = 0; i < n; i++)
      F[i * L->bs + L->eint] = F[i * L->bs + L->E] - CsphDot(&X[i * L->bs + L->u], &F[i * L->bs + L->u]);
  PetscCall(PetscLogEventEnd(r->ev.rhs, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphRHSOwnDensity(CsphRHS *r, const PetscReal *X, PetscReal *rho_own, PetscBool *interior)
{
  const PetscInt n = r->halo->nown;
  PetscBool      ok, *in;
  PetscReal     *s;

  PetscFunctionBegin;
  PetscCall(Prepare(r, X, &ok));
  if (!ok) {
    for (PetscInt i = 0; i < n; i++) {
      rho_own[i]  = PETSC_MAX_REAL;
      interior[i] = PETSC_FALSE;
    }
    PetscFunctionReturn(0);
  }
  PetscCall(PetscMalloc2(r->rec.n, &s, r->rec.n, &in));
  PetscCall(OwnSums(r, s, in));
  for (PetscInt k = 0; k < r->rec.n; k++) {
    const CsphPart *p = &r->ps[k];
    if (p->src >= n) continue;
    rho_own[p->src]  = p->rho * s[k];
    interior[p->src] = in[k];
  }
  PetscCall(PetscFree2(s, in));
  PetscFunctionReturn(0);
}

/* Cell lists over owned + halo + mirror records, the cell-sorted copy the passes walk and its pair list. */
PetscErrorCode CsphRHSNeighbours(CsphRHS *r)
{
  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(r->ev.neigh, 0, 0, 0, 0));
  const PetscInt stride = (PetscInt)(sizeof(CsphPart) / sizeof(PetscReal));
  PetscReal      href;
  PetscInt       nlev;
  PetscCall(SearchH(r, &href, &nlev));
  if (nlev > 1) {
    PetscCall(CsphCellListBuildLevels(&r->cl, r->rec.n, &r->rec.p[0].x[0], &r->rec.p[0].h, stride,
                                      r->ph->kernel.support, r->hmax, nlev, r->rec.key));
    for (PetscInt k = 0; k < r->rec.n; k++) r->ps[k] = r->rec.p[r->cl.order[k]];
  } else {
    PetscCall(CsphCellListBuild(&r->cl, r->rec.n, &r->rec.p[0].x[0], stride, r->ph->kernel.support * href, r->rec.key));
    for (PetscInt k = 0; k < r->rec.n; k++) r->ps[k] = r->rec.p[r->cl.order[k]];
    PetscCall(CsphCellListLarge(&r->cl, r->rec.n, &r->ps[0].h, stride, href));
  }
  PetscCall(CsphCellListPairs(&r->cl, r->rec.n, r->ps, r->rec.nown));
  PetscCall(PetscLogEventEnd(r->ev.neigh, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

typedef struct {
  const CsphPart *ps;
  CsphPairVisitor fn;
  void           *ctx;
} VisitCtx;

static void Visit(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab, void *vctx)
{
  VisitCtx *c = (VisitCtx *)vctx;
  (void)dx;
  (void)r2;
  (void)hab;
  c->fn(&c->ps[i], &c->ps[j], c->ctx);
}

PetscErrorCode CsphRHSVisitPairs(CsphRHS *r, CsphPairVisitor fn, void *ctx)
{
  VisitCtx c = {r->ps, fn, ctx};

  PetscFunctionBegin;
  CsphCellWalk(&r->cl, r->ps, Visit, &c);
  PetscFunctionReturn(0);
}
