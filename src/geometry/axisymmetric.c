/* Axisymmetric (r-z) geometry: particles are tori of mass m at radius r (docs/method.md sec. 2),
   every 1/r and hoop term of the talk's scheme is here (eqs. 12-14; docs/method-notes.md 2-4). */
#include <csph/geometry.h>
#include <csph/stress.h>
#if CSPH_DIM == 2 /* the r-z half-plane: a 2-D build geometry (geometry.c registers it there only) */

static PetscReal Radius(const PetscReal x[CSPH_DIM])
{
  return x[0];
}
/* h = eta sqrt(S), S = V/r the cross-section in the r-z half-plane */
static PetscReal Size(PetscReal V, PetscReal r)
{
  return PetscSqrtReal(V / r);
}
/* a torus of unit cross-section at radius r holds 2 pi r of volume */
static PetscReal Measure(const PetscReal x[CSPH_DIM])
{
  return 2.0 * PETSC_PI * x[0];
}
static const CsphScheme *PairScheme(const CsphScheme *configured)
{
  return configured;
}

/* Conservative schemes switch to parshikov2000 near the axis (docs/method.md sec. 3-4) */
static void AxisWeight(const CsphScheme *s, PetscReal zone, PetscReal blend, PetscInt n, CsphPart *p)
{
  for (PetscInt i = 0; i < n; i++) p[i].beta = s->conservative ? CsphAxisWeight(p[i].r, p[i].h, zone, blend) : 0.0;
}

/* Hoop terms of eqs. 12-14, blended with beta near the axis (docs/method-notes.md 4), with the
   stress of a solid (docs/method-notes.md 11): the conservative pair sums approximate
   (1/(rho r)) div(r sigma), which leaves -sigma_tt/(rho r) e^r; the f = 1 sums the plain r-z
   divergence of sigma, which leaves (sigma_rr - sigma_tt)/(rho r) e^r + sigma_rz/(rho r) e^z and,
   for the energy, (sigma.U)_r/(rho r). */
static void Sources(const CsphSourceCtx *ctx, PetscInt n, const CsphPart *pu, PetscReal *F)
{
  const CsphStateLayout *L = ctx->layout;
  for (PetscInt i = 0; i < n; i++) {
    const CsphPart *p  = &pu[i];
    PetscReal      *f  = &F[i * L->bs];
    const PetscReal ir = 1.0 / p->r, ur = p->u[0];
    const PetscReal w0 = ctx->scheme->conservative ? p->beta : 1.0; /* weight of the f = 1 scheme */
    /* with the zone's energy exchanged by the pairs (a conservative scheme's own factor), the
       energy equation is eq. 14 with condition 2: no source */
    const PetscReal wE = ctx->scheme->conservative && ctx->exchange ? 0.0 : w0;
    f[L->eps] += ur * ir;
    if (L->nstress > 0) {
      const PetscReal *S = &ctx->X[p->src * L->bs + L->stress], Stt = -(S[CSPH_S_RR] + S[CSPH_S_ZZ]);
      const PetscReal  irho = ir / p->rho;
      f[L->u] += ((1.0 - w0) * (p->P - Stt) + w0 * (S[CSPH_S_RR] - Stt)) * irho;
      f[L->u + 1] += wE * S[CSPH_S_RZ] * irho; /* with the exchange the zone's z-force is conservative: none */
      f[L->E] += wE * ((S[CSPH_S_RR] - p->P) * ur + S[CSPH_S_RZ] * p->u[1]) * irho;
      continue;
    }
    f[L->u] += (1.0 - w0) * p->P / p->rho * ir;
    f[L->E] -= wE * p->P * ur / p->rho * ir;
  }
}

/* A ghost torus across the axis keeps the cross-section S of its source at its own radius:
   V = S r' (docs/method-notes.md 4) */
static void Mirror(PetscInt k, CsphPart *g)
{
  if (k != 0) return;
  const PetscReal rg = PetscAbsReal(g->x[0]);
  g->V *= rg / g->r;
  g->r = rg;
}

static const CsphGeometry axisymmetric = {"axisymmetric", 2.0 * PETSC_PI, PETSC_TRUE, Radius,  Size,
                                          Measure,        PairScheme,     AxisWeight, Sources, Mirror};

PetscErrorCode CsphGeometryGet_Axisymmetric(void *obj)
{
  *(const CsphGeometry **)obj = &axisymmetric;
  return 0;
}
#endif
