/* The force pass of the contact-SPH schemes (docs/method.md eqs. 12-17), shared by every geometry:
   the geometry enters only through V, r, beta in the pair records and the pair factor K. Each
   pair within the kernel support is visited once (src/neighbours/walk.h) and updates both
   particles; accumulators of ghosts are discarded.

   Sign conventions: e = e_ab = (x_a - x_b)/|x_a - x_b| points from b to a; contact states are
   projected on n (e_ba = -e, or L_ab^-1 e_ba with the correction), l = a, r = b;
   W' = dW/dq < 0, so c_a = V_b K_a W'/h_ab < 0. docs/method-notes.md derives every line. */
#include <csph/rhs.h>
#include "../neighbours/walk.h"

typedef struct {
  const CsphPart       *ps;
  const CsphGrad       *gs;
  CsphAcc              *acc;
  CsphKernelType        kt;
  PetscReal             sigma;
  CsphPairFactorFn      K;
  CsphRiemannFn         rs; /* NULL: the acoustic solver, inlined */
  CsphLimiterFn         lim;
  CsphLimiterKind       limkind;
  PetscBool             shock;    /* two-shock impedance (CsphShockImpedance) */
  const CsphMaterials  *mats;     /* per material: shock slope, lowest pressure; pair table */
  const CsphPart       *rec;      /* the records in their unsorted order (a mirror ghost's source) */
  const PetscInt       *msrc;     /* mirror ghost -> its source (indices >= nreal) */
  const PetscInt       *mbc;      /* mirror ghost -> the boundary it mirrors */
  PetscInt              nreal;    /* owned + halo records; mirror ghosts follow */
  PetscBool             split;    /* -csph_strain split */
  PetscReal             gshear;   /* -csph_gas_shear */
  PetscBool             ownz;     /* -csph_contact_impedance own */
  PetscBool             exchange; /* -csph_axis_energy exchange: the scheme's own factor in the zone's energy terms */
  PetscReal             pbg;      /* ... and the background pressure of the zone's axial force */
  const PetscReal      *rho0;     /* reference densities of the owned + halo records */
  const CsphSolidPart  *ss;       /* solids: stress and shear impedance per sorted record (NULL: a gas run) */
  CsphSolidAcc         *sacc;     /* ... velocity-gradient accumulators */
  const CsphStressGrad *sg;       /* ... stress gradients (MUSCL) */
  const CsphAnisoPart  *as;       /* -csph_h_aniso: inverse smoothing tensors per sorted record (NULL: isotropic) */
  const CsphFullL      *ls;       /* ... -csph_h_aniso_form gradient: full L^-1 per sorted record (NULL: symmetric) */
} ForceCtx;

static inline const CsphMaterialPair *MaterialPair(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b)
{
  return &ctx->mats->pair[a->mat * CSPH_MAX_MATERIALS + b->mat];
}

/* The pair of a particle with its own mirror image (axis, wall, plane of symmetry) uses the gradient law of
   CsphKernelGradSelfImage. The bell-shaped kernel's W' vanishes at q = 0, so the image's push
   and the compression it causes would fade just as a particle closes on the wall, and a
   particle driven at the axis collapses onto r = 0 (Noh, axis inflow). Below the q of the
   largest |W'| this pair's |W'| grows as q_peak/q: the coupling to the image then scales like
   that of a finite-volume cell to its wall face, 1/(distance to the wall), continuous at q_peak,
   and the wall's push diverges as the particle closes on it (the work to reach it, the integral
   of dr/r, is unbounded). Holding |W'| at its peak instead (Thomas & Couchman 1992) still let the
   Mach 77 axis inflow reach r = 1e-13. Other pairs, and every lattice the scheme is tested on,
   keep the plain W' (the first square row sits at q = 0.74 from its image: r = dx/2,
   h = 1.35 dx). docs/method-notes.md 4. */
/* Whether one of a, b is the other's mirror image. Every such pair takes the gradient law above (rigid false); the
   first-order states of the wall's Riemann problem (rigid true) are a wall's and the axis's only: across a plane of
   symmetry the image is the particle's real neighbour of the whole body, reconstructed as an ordinary pair, so half a
   body is the whole one (to round-off while no particle comes within q_peak of its image; method-notes 13). */
static inline PetscBool ImageOf(const ForceCtx *ctx, const CsphPart *g, const CsphPart *o, PetscBool rigid)
{
  return (PetscBool)(g->src >= ctx->nreal && ctx->msrc[g->src] == o->src &&
                     (!rigid || ctx->mbc[g->src] != CSPH_BC_SYMMETRY));
}
static inline PetscBool SelfImage(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, PetscBool rigid)
{
  return (PetscBool)(ImageOf(ctx, b, a, rigid) || ImageOf(ctx, a, b, rigid));
}
static inline PetscReal GradWPair(const ForceCtx *ctx, PetscBool self, PetscReal d, PetscReal hab)
{
  return self ? CsphKernelGradSelfImage(ctx->kt, ctx->sigma, d, hab) : CsphKernelGrad(ctx->kt, ctx->sigma, d, hab);
}

/* y = (A + B)/2 x for row-major A, B (-csph_h_aniso_form gradient) */
static inline void FullMean(const PetscReal A[CSPH_DIM * CSPH_DIM], const PetscReal B[CSPH_DIM * CSPH_DIM],
                            const PetscReal x[CSPH_DIM], PetscReal y[CSPH_DIM])
{
  for (int a = 0; a < CSPH_DIM; a++) {
    y[a] = 0.0;
    for (int b = 0; b < CSPH_DIM; b++) y[a] += 0.5 * (A[a * CSPH_DIM + b] + B[a * CSPH_DIM + b]) * x[b];
  }
}

/* The isotropic h of the same area (volume) as the pair's ellipse: det(G)^(-1/dim) */
static inline PetscReal AnisoMeanH(const PetscReal Ga[CSPH_NSYM], const PetscReal Gb[CSPH_NSYM])
{
  PetscReal G[CSPH_NSYM];
  for (int c = 0; c < CSPH_NSYM; c++) G[c] = 0.5 * (Ga[c] + Gb[c]);
  return CSPH_DIM == 2 ? 1.0 / PetscSqrtReal(CsphSymDet(G)) : 1.0 / PetscCbrtReal(CsphSymDet(G));
}

/* The owned or halo record a record stands for: itself, or the source of a mirror ghost (of a
   mirror, at corners) */
static inline PetscInt SourceIndex(const ForceCtx *ctx, const CsphPart *p)
{
  PetscInt i = p->src;
  while (i >= ctx->nreal) i = ctx->msrc[i];
  return i;
}

/* A mirror ghost g across a wall r = R (axisymmetric: its radius differs from its source's) pairs
   with a as g's source b pairs with a's image a'; the two pairs are mirror images with the same P*
   and U*, and m_a e_a(a, g) = m_b e_b(b, a') cancels them in the totals, which the scheme's own
   factors do not (r = R is no symmetry of the r-z equations: the wall leaked energy). Their mean,
   per unit V_g (docs/method-notes.md 4): [K(r_a, r_g) + (r_b r_a')/(r_g r_a) K(r_b, r_a')]/2, with
   r_b = 2R - r_g, r_a' = 2R - r_a. Returns 0 if g is no such ghost (planar, 3-D, the axis's |r|). */
static inline PetscReal WallMeanK(const ForceCtx *ctx, const CsphPart *a, const CsphPart *g)
{
  if (g->src < ctx->nreal) return 0.0;
  const PetscReal rb = ctx->rec[SourceIndex(ctx, g)].r;
  if (rb == g->r) return 0.0;
  const PetscReal ra1 = rb + g->r - a->r;
  return 0.5 * (ctx->K(a->r, g->r) + (rb * ra1) / (g->r * a->r) * ctx->K(rb, ra1));
}

/* K_a mixes the scheme's pair factor and the near-axis scheme with weight beta_a: c_a, c_b of the
   strain and radial momentum terms. The energy and the axial (z) momentum terms use e_a, e_b: the
   same (-csph_axis_energy blend, the talk's switch), or the scheme's own symmetric factor
   K(r_a, r_b) for every pair touching the zone (exchange), so that m_a e_a/rho_a = m_b e_b/rho_b
   and the pair's energy and z-momentum exchanges cancel in the totals (docs/method-notes.md 4);
   the radial force keeps the blend that balances the hoop term next to the axis, and the work
   the forces do differently goes into e. Away from the zone (beta_a = beta_b = 0) and a wall r = R
   they coincide. */
static inline void PairFactors(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, PetscReal gw, PetscReal *ca,
                               PetscReal *cb, PetscReal *ea, PetscReal *eb)
{
  const PetscReal Ka = (1.0 - a->beta) * ctx->K(a->r, b->r) + a->beta * 2.0 / b->r;
  const PetscReal Kb = (1.0 - b->beta) * ctx->K(b->r, a->r) + b->beta * 2.0 / a->r;
  PetscReal       Kw;
  *ca = b->V * Ka * gw;
  *cb = a->V * Kb * gw;
  /* across a wall r = R the energy and axial terms take the mean of the mirror pairs' weights; the
     radial force and the strain keep their own, which balance a state at rest at the wall (the ghost
     lattice continuing the torus lattice), and AxialBackground keeps the axial balance at rest */
  if (ctx->exchange && a->beta == 0 && b->beta == 0 &&
      ((Kw = WallMeanK(ctx, a, b)) > 0 || (Kw = WallMeanK(ctx, b, a)) > 0)) {
    const PetscBool ghostb = (PetscBool)(b->src >= ctx->nreal); /* the ghost's own side is discarded */
    *ea                    = ghostb ? b->V * Kw * gw : *ca;
    *eb                    = ghostb ? *cb : a->V * Kw * gw;
    return;
  }
  if (ctx->exchange && (a->beta > 0 || b->beta > 0)) {
    /* symmetric in a, b; inside the zone the arithmetic-radius factor 4/(r_a + r_b), the harmonic
       mean of the near-axis scheme's two factors 2/r_b and 2/r_a: per unit mass V_b K stays within
       2 S_b, where the harmonic scheme's 1/r_a + 1/r_b grows as r_b/r_a for a particle closing on
       the axis (docs/method-notes.md 4) */
    const PetscReal bm = PetscMax(a->beta, b->beta);
    const PetscReal K  = (1.0 - bm) * ctx->K(a->r, b->r) + bm * 4.0 / (a->r + b->r);
    *ea                = b->V * K * gw;
    *eb                = a->V * K * gw;
  } else {
    *ea = *ca;
    *eb = *cb;
  }
}

/* The axial force of a pair touching the zone is e_a P* (the symmetric factor: z-momentum cancels
   pair by pair) plus (c_a - e_a) p_bg: the background pressure p_bg acts with the near-axis scheme's
   factor. Why: e_a per unit mass is S_b (1 + r_b/r_a) or 4 S_b r_b/(r_a + r_b), not the 2 S_b of the
   f = 1 scheme, and the r_b it carries does not cancel above and below a particle unless the rows
   there sit at equal radii (a square lattice); on a graded lattice at rest the first particle next to
   the axis was pushed along it at 6e4 m/s^2 (docs/method-notes.md 4). Outside the zone c_a = e_a and
   the term is 0; with p_bg = 0 the zone conserves z-momentum exactly. Returns (c_a - e_a) p_bg/rho_a. */
static inline PetscReal AxialBackground(const ForceCtx *ctx, PetscReal c, PetscReal e, PetscReal rho)
{
  return (c - e) / rho * ctx->pbg;
}

/* The contact solution (P*, U*) of the projected states l, r with densities rhol, rhor; the
   shock impedance first if asked for; P* floored by the pair table (-p_inf, 0 for a gas). */
static inline void Solve(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, PetscReal rhol, PetscReal rhor,
                         CsphContactState *l, CsphContactState *r, PetscReal *Ps, PetscReal *Us)
{
  if (ctx->shock) CsphShockImpedance(l, r, rhol, rhor, ctx->mats->shock_s[a->mat], ctx->mats->shock_s[b->mat]);
  if (ctx->rs) ctx->rs(l, r, Ps, Us);
  else CsphRiemannAcoustic(l, r, Ps, Us);
  *Ps = PetscMax(*Ps, MaterialPair(ctx, a, b)->pfloor);
}

/* -csph_strain split (docs/method-notes.md 7c): the strain of eq. 12/15 is
     d eps_a/dt -= c_a (Ubar - U_a^R) + c'_a (U* - Ubar),
   Ubar the mean of the two contact states (for linear fields the exact corrected divergence)
   and U* - Ubar the Riemann part, which inside a shock is of order one. The talk hands that part
   to a with weight c_a ~ V_b and to b with c_b ~ V_a, a volume-neutral exchange; but eps
   integrates dV/V, and a particle that gives volume as the cold member of its pairs ahead of a
   shock and takes it back as the hot member behind it keeps a net expansion (measured: a strong
   shock 25 % short of its density jump at every resolution). With
   c'_a = c_a (xi_a + xi_b) / (2 xi_b), xi = rho0/rho, V0_a c'_a = V0_b c'_b holds (V0 = m/(g rho0),
   fixed per particle), so the exchange is neutral in the reference volumes and cancels along a
   particle's path through a steady shock. Between equal states c' = c; momentum and energy are
   untouched. These are the weights c'_a, c'_b. */
static inline PetscReal RefRatio(const ForceCtx *ctx, const CsphPart *p)
{
  return ctx->rho0[SourceIndex(ctx, p)] / p->rho;
}
static inline void SplitWeights(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, PetscReal ca, PetscReal cb,
                                PetscReal *wa, PetscReal *wb)
{
  /* the ratio of the two compressions, bounded: a strong shock's own (4 in gamma = 5/3, 6 in 1.4,
     16 across a cylindrical one) needs no more than 3 to keep the jump (measured: 3 gives Noh's
     plateaus within 0.4 %, 2 leaves 5 % of the deficit), while an unbounded weight amplifies the
     noise of a contact of very unequal compressions next to a shock without limit (Toro's test 3:
     a 10:1 contact behind a Mach-170 shock, whose particles were blown to 1/200 of the density) */
  const PetscReal r = PetscMin(PetscMax(RefRatio(ctx, a) / RefRatio(ctx, b), 1.0 / 3.0), 3.0);
  *wa               = ca * 0.5 * (1.0 + r);
  *wb               = cb * 0.5 * (1.0 + 1.0 / r);
}

/* The shear contact problem along nh: tangential velocities vl, vr and tractions tl, tr with the
   shear impedances Zl, Zr, the acoustic solution of the same form as the normal one
   (rho du_t/dt = d sigma_nt/dn, d sigma_nt/dt = G du_t/dn): traction ts and velocity vs at the
   contact. Against a fluid (Z = 0) the traction is the fluid's, zero: free slip. */
static inline void ShearContact(PetscReal Zl, PetscReal Zr, const PetscReal vl[CSPH_DIM], const PetscReal vr[CSPH_DIM],
                                const PetscReal tl[CSPH_DIM], const PetscReal tr[CSPH_DIM], PetscReal ts[CSPH_DIM],
                                PetscReal vs[CSPH_DIM])
{
  const PetscReal z = Zl + Zr;
  for (int k = 0; k < CSPH_DIM; k++) {
    ts[k] = z > 0 ? (Zl * tr[k] + Zr * tl[k] + Zl * Zr * (vr[k] - vl[k])) / z : 0.0;
    vs[k] = z > 0 ? (Zl * vl[k] + Zr * vr[k] + tr[k] - tl[k]) / z : 0.5 * (vl[k] + vr[k]);
  }
}
/* -csph_gas_shear: the shear impedances of a pair of fluids, a fraction of the two particles'
   own acoustic impedances rho c (docs/method-notes.md 7d: the tangential contact problem damps the
   strained lattice's shear mode, which the normal one cannot see); 0 gives the inviscid free
   slip. Not the impedances of the reconstructed states nor the two-shock ones Solve leaves in l.Z:
   across a contact MUSCL takes a side's density toward the other's (LeBlanc's 1e-3 gas met the
   1e3 times denser one at 0.4), and rho c (1 + s |du|/c) of a cold gas ahead of a strong shock is
   thousands of times its rho c. Either gives the light particle a shear drag far stiffer than the
   time step (measured: LeBlanc's first light column thrown back at -84 in 4 steps of cfl/10). */
static inline void FluidShear(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, PetscReal *Zl, PetscReal *Zr)
{
  *Zl = ctx->gshear * a->Z;
  *Zr = ctx->gshear * b->Z;
}
/* First order (eqs. 12-14): particle values are the contact states. */
static inline void PairFirstOrder(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab,
                                  void *vctx)
{
  const ForceCtx  *ctx = (const ForceCtx *)vctx;
  const CsphPart  *a = &ctx->ps[i], *b = &ctx->ps[j];
  CsphAcc         *fa = &ctx->acc[i], *fb = &ctx->acc[j];
  const PetscReal  d = PetscSqrtReal(r2), gw = GradWPair(ctx, SelfImage(ctx, a, b, PETSC_FALSE), d, hab);
  PetscReal        e[CSPH_DIM], Ps, Us, ca, cb, ea, eb;
  CsphContactState l, r;

  for (int k = 0; k < CSPH_DIM; k++) e[k] = dx[k] / d;
  l.P = a->P;
  l.Z = a->Z;
  l.U = -CsphDot(a->u, e);
  r.P = b->P;
  r.Z = b->Z;
  r.U = -CsphDot(b->u, e);
  Solve(ctx, a, b, a->rho, b->rho, &l, &r, &Ps, &Us);
  PairFactors(ctx, a, b, gw, &ca, &cb, &ea, &eb);
  const PetscReal ta = ca / a->rho * Ps, tb = cb / b->rho * Ps, za = ea / a->rho * Ps, zb = eb / b->rho * Ps;
  if (ctx->split) {
    const PetscReal Um = 0.5 * (l.U + r.U);
    PetscReal       wa, wb;
    SplitWeights(ctx, a, b, ca, cb, &wa, &wb);
    fa->deps -= ca * (Um - l.U) + wa * (Us - Um);
    fb->deps += cb * (Um - r.U) + wb * (Us - Um);
  } else {
    fa->deps -= ca * (Us - l.U);
    fb->deps += cb * (Us - r.U);
  }
  for (int k = 0; k < CSPH_DIM; k++) fa->du[k] -= (k ? za + AxialBackground(ctx, ca, ea, a->rho) : ta) * e[k];
  fa->dE += ea / a->rho * Ps * Us;
  for (int k = 0; k < CSPH_DIM; k++) fb->du[k] += (k ? zb + AxialBackground(ctx, cb, eb, b->rho) : tb) * e[k];
  fb->dE -= eb / b->rho * Ps * Us;
  if (ctx->gshear > 0) { /* the tangential contact problem, as in PairGeneral */
    PetscReal vl[CSPH_DIM], vr[CSPH_DIM], zero[CSPH_DIM] = {0}, ts[CSPH_DIM], vs[CSPH_DIM], Zsl, Zsr;
    for (int k = 0; k < CSPH_DIM; k++) {
      vl[k] = a->u[k] + l.U * e[k];
      vr[k] = b->u[k] + r.U * e[k];
    }
    FluidShear(ctx, a, b, &Zsl, &Zsr);
    ShearContact(Zsl, Zsr, vl, vr, zero, zero, ts, vs);
    const PetscReal w = CsphDot(ts, vs);
    for (int k = 0; k < CSPH_DIM; k++) {
      fa->du[k] -= (k ? ea / a->rho : ca / a->rho) * ts[k];
      fb->du[k] += (k ? eb / b->rho : cb / b->rho) * ts[k];
    }
    fa->dE -= ea / a->rho * w;
    fb->dE += eb / b->rho * w;
  }
}

/* Contact solution of the states ql, qr (rho, P, U) projected on n. The impedances: -csph_contact_impedance
   reconstructed takes rho c of the reconstructed density, own the particles' own rho c and rho (docs/method-notes.md
   7f: across LeBlanc's contact MUSCL takes the light side's density 400-fold toward the heavy side's, and the light
   particle's contact problem became stiffer than the time step, which launched its shock at twice its speed). */
static inline void Contact(const ForceCtx *ctx, const CsphPart *a, const CsphPart *b, const PetscReal *ql,
                           const PetscReal *qr, const PetscReal n[CSPH_DIM], CsphContactState *l, CsphContactState *r,
                           PetscReal *Ps, PetscReal *Us)
{
  l->P = ql[CSPH_Q_P];
  l->U = CsphDot(&ql[CSPH_Q_U], n);
  r->P = qr[CSPH_Q_P];
  r->U = CsphDot(&qr[CSPH_Q_U], n);
  if (ctx->ownz) {
    l->Z = a->Z;
    r->Z = b->Z;
    Solve(ctx, a, b, a->rho, b->rho, l, r, Ps, Us);
  } else {
    l->Z = ql[CSPH_Q_RHO] * a->Z / a->rho;
    r->Z = qr[CSPH_Q_RHO] * b->Z / b->rho;
    Solve(ctx, a, b, ql[CSPH_Q_RHO], qr[CSPH_Q_RHO], l, r, Ps, Us);
  }
}

/* The slope limiter: the built-in ones inline, others through the table */
static inline PetscReal Limit(const ForceCtx *ctx, PetscReal d, PetscReal D)
{
  switch (ctx->limkind) {
  case CSPH_LIMITER_VANLEER: return CsphVanLeer(d, D);
  case CSPH_LIMITER_MINMOD: return CsphMinmod(d, D);
  case CSPH_LIMITER_MC: return CsphMC(d, D);
  default: return ctx->lim(d, D);
  }
}

/* Limited states at the pair midpoint: q_l = q_a + lim(grad q_a . (x_b - x_a), q_b - q_a)/2,
   q_r likewise from b; ql, qr hold the particle values on entry. */
static inline void Muscl(const ForceCtx *ctx, const CsphPart *a, const CsphGrad *ga, const CsphGrad *gb,
                         const PetscReal dx[CSPH_DIM], PetscReal *ql, PetscReal *qr)
{
  PetscReal l2[CSPH_NQ], r2s[CSPH_NQ];
  for (int k = 0; k < CSPH_NQ; k++) {
    const PetscReal D  = qr[k] - ql[k];
    PetscReal       dl = 0.5 * Limit(ctx, -CsphDot(ga->g[k], dx), D);
    PetscReal       dr = 0.5 * Limit(ctx, -CsphDot(gb->g[k], dx), D);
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
       Sedov; no bound breaks LeBlanc. (Both particles are of one material: the pair table.) */
    if (k == CSPH_Q_P) {
      const PetscReal pmin = ctx->mats->pmin[a->mat], pa = ql[k] - pmin, pb = qr[k] - pmin;
      dl = PetscMax(PetscMin(dl, pa), -0.5 * pa);
      dr = PetscMin(PetscMax(dr, -pb), 0.5 * pb);
    }
    l2[k]  = ql[k] + dl;
    r2s[k] = qr[k] - dr;
  }
  /* positivity: a pair whose reconstructed density or pressure (above the material's lowest, so
     a solid in tension is reconstructed too) is not positive stays first order */
  const PetscReal pmin = ctx->mats->pmin[a->mat];
  if (l2[CSPH_Q_RHO] > 0 && r2s[CSPH_Q_RHO] > 0 && l2[CSPH_Q_P] > pmin && r2s[CSPH_Q_P] > pmin)
    for (int k = 0; k < CSPH_NQ; k++) {
      ql[k] = l2[k];
      qr[k] = r2s[k];
    }
}

/* Solids (Parshikov & Medin 2002; docs/method-notes.md 11): the traction S.n of the deviator on
   the unit normal nh, split into its normal part snn = nh.S.nh, which enters the normal contact
   problem as P - snn with the longitudinal impedance, and its tangential part t = S.nh - snn nh. */
static inline void Traction(const PetscReal S[CSPH_NSYM], const PetscReal nh[CSPH_DIM], PetscReal t[CSPH_DIM],
                            PetscReal *snn)
{
  CsphSymMult(S, nh, t);
  *snn = CsphDot(t, nh);
  for (int k = 0; k < CSPH_DIM; k++) t[k] -= *snn * nh[k];
}
/* velocity gradient of a particle: G_ij += -c (U*_i - U_i) m_j (the strain's divergence, eq. 12/15,
   is its trace) */
static inline void GradAdd(CsphSolidAcc *g, PetscReal c, const PetscReal us[CSPH_DIM], const PetscReal u[CSPH_DIM],
                           const PetscReal m[CSPH_DIM])
{
  for (int i = 0; i < CSPH_DIM; i++)
    for (int j = 0; j < CSPH_DIM; j++) g->gu[i * CSPH_DIM + j] -= c * (us[i] - u[i]) * m[j];
}

/* The stress of the two sides at the pair midpoint, limited as the other quantities (the same
   half-increments that may not cross); no bound like the pressure's: a deviator has no sign. */
static inline void MusclStress(const ForceCtx *ctx, const CsphStressGrad *ga, const CsphStressGrad *gb,
                               const PetscReal dx[CSPH_DIM], PetscReal *Sl, PetscReal *Sr)
{
  for (int c = 0; c < CSPH_NSYM; c++) {
    const PetscReal D  = Sr[c] - Sl[c];
    PetscReal       dl = 0.5 * Limit(ctx, -CsphDot(ga->g[c], dx), D);
    PetscReal       dr = 0.5 * Limit(ctx, -CsphDot(gb->g[c], dx), D);
    if (PetscAbsReal(dl + dr) > PetscAbsReal(D)) {
      const PetscReal f = D / (dl + dr);
      dl *= f;
      dr *= f;
    }
    Sl[c] += dl;
    Sr[c] -= dr;
  }
}

static inline PetscBool WallGhost(const ForceCtx *ctx, const CsphPart *p)
{
  return (PetscBool)(p->src >= ctx->nreal && CsphBCRigid((CsphBCType)ctx->mbc[p->src]));
}

/* MUSCL and/or correction (eqs. 15-17). muscl, kgc are compile-time constants at the call
   sites below, so each variant compiles to its own loop. */
static inline void PairGeneral(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab,
                               const ForceCtx *ctx, PetscBool muscl, PetscBool kgc, PetscBool solid)
{
  const CsphPart *a = &ctx->ps[i], *b = &ctx->ps[j];
  CsphAcc        *fa = &ctx->acc[i], *fb = &ctx->acc[j];
  const PetscBool self = SelfImage(ctx, a, b, PETSC_TRUE);
  const PetscReal d    = PetscSqrtReal(r2);
  PetscReal       ql[CSPH_NQ], qr[CSPH_NQ], e[CSPH_DIM], n[CSPH_DIM], ca, cb, ea, eb, Ps, Us, gw;

  for (int k = 0; k < CSPH_DIM; k++) e[k] = dx[k] / d;
  /* -csph_h_aniso: the elliptic kernel's true gradient (e its direction) or its W' along e_ab, 0 outside the ellipse
     (inside the circle of its long axis the search used); a particle's pair with its own image keeps the isotropic
     wall law at the ellipse's mean h */
  if (ctx->as && !self) {
    gw = ctx->ls ? CsphAnisoGradTrue(ctx->kt, ctx->sigma, ctx->as[i].G, ctx->as[j].G, dx, e)
                 : CsphAnisoGrad(ctx->kt, ctx->sigma, ctx->as[i].G, ctx->as[j].G, dx, d);
    if (gw == 0.0) return;
  } else
    gw = GradWPair(ctx, SelfImage(ctx, a, b, PETSC_FALSE), d, ctx->as ? AnisoMeanH(ctx->as[i].G, ctx->as[j].G) : hab);
  for (int k = 0; k < CSPH_DIM; k++) {
    n[k]             = -e[k];
    ql[CSPH_Q_U + k] = a->u[k];
    qr[CSPH_Q_U + k] = b->u[k];
  }
  ql[CSPH_Q_RHO] = a->rho;
  ql[CSPH_Q_P]   = a->P;
  qr[CSPH_Q_RHO] = b->rho;
  qr[CSPH_Q_P]   = b->P;
  /* the pair table decides whether the pair is reconstructed (not across a material
     interface). Nor is a particle's pair with its own mirror image: that pair is the wall's
     Riemann problem, and by the mirror symmetry the reconstructed normal velocities meet at 0
     on the wall, which would take away the wall's reaction (Noh: the particle at the axis is
     not stopped, overheats and throws out its neighbour); the first-order pair is the
     reflecting-wall Godunov condition */
  PetscReal Sl[CSPH_NSYM], Sr[CSPH_NSYM];
  if (solid)
    for (int c = 0; c < CSPH_NSYM; c++) {
      Sl[c] = ctx->ss[i].S[c];
      Sr[c] = ctx->ss[j].S[c];
    }
  if (muscl && MaterialPair(ctx, a, b)->reconstruct && !self) {
    Muscl(ctx, a, &ctx->gs[i], &ctx->gs[j], dx, ql, qr);
    if (solid) MusclStress(ctx, &ctx->sg[i], &ctx->sg[j], dx, Sl, Sr);
  }
  if (kgc) {
    /* symmetric L_ab^-1 = (L_a^-1 + L_b^-1)/2 keeps the pair force antisymmetric */
    const PetscReal *La = ctx->gs[i].Li, *Lb = ctx->gs[j].Li;
    PetscReal        Lab[CSPH_NSYM], m[CSPH_DIM];
    for (int c = 0; c < CSPH_NSYM; c++) Lab[c] = 0.5 * (La[c] + Lb[c]);
    if (ctx->ls) FullMean(ctx->ls[i].L, ctx->ls[j].L, e, m);
    else CsphSymMult(Lab, e, m);
    for (int k = 0; k < CSPH_DIM; k++) n[k] = -m[k];
  }
  /* solids: the normal stress joins the pressure of each side (reconstructed above with MUSCL) */
  PetscReal nn = 1.0, nh[CSPH_DIM] = {0}, tl[CSPH_DIM] = {0}, tr[CSPH_DIM] = {0}, ts[CSPH_DIM], vs[CSPH_DIM],
            us[CSPH_DIM];
  const PetscBool tangential = (PetscBool)(solid || ctx->gshear > 0);
  if (tangential) {
    nn = PetscSqrtReal(CsphDot(n, n));
    for (int k = 0; k < CSPH_DIM; k++) nh[k] = n[k] / nn;
  }
  if (solid) {
    PetscReal snl, snr;
    Traction(Sl, nh, tl, &snl);
    Traction(Sr, nh, tr, &snr);
    ql[CSPH_Q_P] -= snl;
    qr[CSPH_Q_P] -= snr;
  }
  CsphContactState l, r;
  Contact(ctx, a, b, ql, qr, n, &l, &r, &Ps, &Us);
  /* a rigid wall pushes and never pulls: a solid leaves it instead of sticking (the axis is a
     symmetry line, not a wall, and carries tension); nor do two materials pull on each other
     (their pair's floor is 0, the pair table): where the contact would be in tension, the two
     faces separate and carry no shear either */
  const PetscBool release = (PetscBool)(solid && (WallGhost(ctx, a) || WallGhost(ctx, b) || a->mat != b->mat));
  if (release) Ps = PetscMax(Ps, 0.0);
  PairFactors(ctx, a, b, gw, &ca, &cb, &ea, &eb);
  /* momentum and energy (eqs. 16-17): exact pair exchange of P~* along n and P~* U~*; a solid's
     traction, or a fluid pair's shear contact (-csph_gas_shear), adds its tangential part -|n| ts
     and that part's work */
  if (tangential) {
    PetscReal       vl[CSPH_DIM], vr[CSPH_DIM], Zsl = 0.0, Zsr = 0.0;
    const PetscReal ul = CsphDot(&ql[CSPH_Q_U], nh), ur = CsphDot(&qr[CSPH_Q_U], nh);
    for (int k = 0; k < CSPH_DIM; k++) {
      vl[k] = ql[CSPH_Q_U + k] - ul * nh[k];
      vr[k] = qr[CSPH_Q_U + k] - ur * nh[k];
    }
    if (release && Ps <= 0) { /* separating faces: no shear */
    } else if (solid && ctx->ss[i].Zs + ctx->ss[j].Zs > 0) Zsl = ctx->ss[i].Zs, Zsr = ctx->ss[j].Zs;
    else FluidShear(ctx, a, b, &Zsl, &Zsr);
    ShearContact(Zsl, Zsr, vl, vr, tl, tr, ts, vs);
    const PetscReal Pw = Ps * Us - nn * CsphDot(ts, vs), ta = ca / a->rho, tb = cb / b->rho, za = ea / a->rho,
                    zb = eb / b->rho;
    for (int k = 0; k < CSPH_DIM; k++) {
      const PetscReal fk = Ps * n[k] - nn * ts[k];
      fa->du[k] += k ? za * fk + AxialBackground(ctx, ca, ea, a->rho) * n[k] : ta * fk;
      fb->du[k] -= k ? zb * fk + AxialBackground(ctx, cb, eb, b->rho) * n[k] : tb * fk;
      us[k] = Us * n[k] / (nn * nn) + vs[k]; /* the contact velocity vector */
    }
    fa->dE += ea / a->rho * Pw;
    fb->dE -= eb / b->rho * Pw;
  } else {
    const PetscReal ta = ca / a->rho * Ps, tb = cb / b->rho * Ps, za = ea / a->rho * Ps, zb = eb / b->rho * Ps;
    for (int k = 0; k < CSPH_DIM; k++) fa->du[k] += (k ? za + AxialBackground(ctx, ca, ea, a->rho) : ta) * n[k];
    fa->dE += ea / a->rho * Ps * Us;
    for (int k = 0; k < CSPH_DIM; k++) fb->du[k] -= (k ? zb + AxialBackground(ctx, cb, eb, b->rho) : tb) * n[k];
    fb->dE -= eb / b->rho * Ps * Us;
  }
  if (kgc) {
    /* strain (eq. 15): each side projects with its own L^-1 */
    const PetscReal *La = ctx->gs[i].Li, *Lb = ctx->gs[j].Li;
    const PetscReal  Zl = l.Z, Zr = r.Z; /* the impedances the contact solution used */
    PetscReal        na[CSPH_DIM], nb[CSPH_DIM];
    if (ctx->ls) {
      FullMean(ctx->ls[i].L, ctx->ls[i].L, e, na);
      FullMean(ctx->ls[j].L, ctx->ls[j].L, e, nb);
    } else {
      CsphSymMult(La, e, na);
      CsphSymMult(Lb, e, nb);
    }
    for (int k = 0; k < CSPH_DIM; k++) na[k] = -na[k];
    if (solid) {
      GradAdd(&ctx->sacc[i], ca, us, a->u, na);
      GradAdd(&ctx->sacc[j], cb, us, b->u, nb);
    }
    const PetscReal ula = CsphDot(&ql[CSPH_Q_U], na), ura = CsphDot(&qr[CSPH_Q_U], na);
    const PetscReal ulb = CsphDot(&qr[CSPH_Q_U], nb), urb = CsphDot(&ql[CSPH_Q_U], nb);
    if (ctx->split) {
      const PetscReal Um = 0.5 * (l.U + r.U);
      PetscReal       wa, wb;
      SplitWeights(ctx, a, b, ca, cb, &wa, &wb);
      fa->deps -= ca * (0.5 * (ula + ura) - CsphDot(a->u, na)) + wa * (Us - Um);
      fb->deps -= cb * (0.5 * (ulb + urb) - CsphDot(b->u, nb)) - wb * (Us - Um);
    } else {
      const PetscReal Ua = CsphContactVelocity(ula, Zl, l.P, ura, Zr, r.P),
                      Ub = CsphContactVelocity(ulb, Zr, r.P, urb, Zl, l.P);
      fa->deps -= ca * (Ua - CsphDot(a->u, na));
      fb->deps -= cb * (Ub - CsphDot(b->u, nb));
    }
    return;
  }
  if (solid) {
    PetscReal nb[CSPH_DIM];
    for (int k = 0; k < CSPH_DIM; k++) nb[k] = -n[k];
    GradAdd(&ctx->sacc[i], ca, us, a->u, n);
    GradAdd(&ctx->sacc[j], cb, us, b->u, nb);
  }
  if (ctx->split) {
    const PetscReal Um = 0.5 * (l.U + r.U);
    PetscReal       wa, wb;
    SplitWeights(ctx, a, b, ca, cb, &wa, &wb);
    fa->deps -= ca * (Um - CsphDot(a->u, n)) + wa * (Us - Um);
    fb->deps += cb * (Um - CsphDot(b->u, n)) + wb * (Us - Um);
  } else {
    fa->deps -= ca * (Us - CsphDot(a->u, n));
    fb->deps += cb * (Us - CsphDot(b->u, n));
  }
}

static inline void PairMuscl(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab, void *c)
{
  PairGeneral(i, j, dx, r2, hab, (const ForceCtx *)c, PETSC_TRUE, PETSC_FALSE, PETSC_FALSE);
}
static inline void PairKgc(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab, void *c)
{
  PairGeneral(i, j, dx, r2, hab, (const ForceCtx *)c, PETSC_FALSE, PETSC_TRUE, PETSC_FALSE);
}
static inline void PairMusclKgc(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab,
                                void *c)
{
  PairGeneral(i, j, dx, r2, hab, (const ForceCtx *)c, PETSC_TRUE, PETSC_TRUE, PETSC_FALSE);
}
/* solids: the same routine with the stress-carrying contact, in each of the four variants */
#define SOLID_PAIR(name, muscl, kgc) \
  static inline void name(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab, void *c) \
  { \
    PairGeneral(i, j, dx, r2, hab, (const ForceCtx *)c, muscl, kgc, PETSC_TRUE); \
  }
SOLID_PAIR(PairSolid, PETSC_FALSE, PETSC_FALSE)
SOLID_PAIR(PairSolidMuscl, PETSC_TRUE, PETSC_FALSE)
SOLID_PAIR(PairSolidKgc, PETSC_FALSE, PETSC_TRUE)
SOLID_PAIR(PairSolidMusclKgc, PETSC_TRUE, PETSC_TRUE)

PetscErrorCode CsphRHSPairs(CsphRHS *r)
{
  const CsphPhysics *ph = r->ph;
  ForceCtx           ctx;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(r->ev.pairs, 0, 0, 0, 0));
  PetscCall(PetscArrayzero(r->acc, r->rec.n));
  ctx.ps       = r->ps;
  ctx.gs       = r->gs;
  ctx.acc      = r->acc;
  ctx.kt       = ph->kernel.type;
  ctx.sigma    = ph->kernel.sigma;
  ctx.K        = ph->pair->K;
  ctx.lim      = ph->limiter.f;
  ctx.limkind  = ph->limiter.kind;
  ctx.rs       = ph->riemann.acoustic ? NULL : ph->riemann.solve;
  ctx.shock    = ph->riemann.shock;
  ctx.mats     = &ph->mats;
  ctx.rec      = r->rec.p;
  ctx.msrc     = r->rec.msrc;
  ctx.mbc      = r->rec.mbc;
  ctx.nreal    = r->rec.nown + r->rec.nhalo;
  ctx.split    = (PetscBool)(ph->strain == CSPH_STRAIN_SPLIT);
  ctx.gshear   = ph->gas_shear;
  ctx.ownz     = (PetscBool)(ph->contact_z == CSPH_CONTACT_Z_OWN);
  ctx.exchange = (PetscBool)(ph->scheme.conservative && ph->axis_energy == CSPH_AXIS_ENERGY_EXCHANGE);
  ctx.pbg      = r->pbg;
  ctx.rho0     = r->k.rho0;
  ctx.ss       = r->ss;
  ctx.sacc     = r->sacc;
  ctx.sg       = r->sgs;
  ctx.as       = r->as;
  ctx.ls       = r->ls;
  if (r->L->nstress > 0) {
    const PetscBool muscl = (PetscBool)(ph->reconstruction == CSPH_RECON_MUSCL);
    const PetscBool kgc   = (PetscBool)(ph->correction == CSPH_CORR_KGC);
    PetscCall(PetscArrayzero(r->sacc, r->rec.n));
    if (muscl && kgc) CsphCellWalk(&r->cl, r->ps, PairSolidMusclKgc, &ctx);
    else if (muscl) CsphCellWalk(&r->cl, r->ps, PairSolidMuscl, &ctx);
    else if (kgc) CsphCellWalk(&r->cl, r->ps, PairSolidKgc, &ctx);
    else CsphCellWalk(&r->cl, r->ps, PairSolid, &ctx);
  } else if (ph->reconstruction == CSPH_RECON_MUSCL && ph->correction == CSPH_CORR_KGC)
    CsphCellWalk(&r->cl, r->ps, PairMusclKgc, &ctx);
  else if (ph->reconstruction == CSPH_RECON_MUSCL) CsphCellWalk(&r->cl, r->ps, PairMuscl, &ctx);
  else if (ph->correction == CSPH_CORR_KGC) CsphCellWalk(&r->cl, r->ps, PairKgc, &ctx);
  else CsphCellWalk(&r->cl, r->ps, PairFirstOrder, &ctx);
  PetscCall(PetscLogEventEnd(r->ev.pairs, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}
