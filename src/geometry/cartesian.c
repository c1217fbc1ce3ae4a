/* Cartesian geometry: planar x-y in the 2-D build, x-y-z in the 3-D build. Particles are
   cells of volume V = m/rho; every scheme has the pair factor 2 and there are no sources. */
#include <csph/geometry.h>

static PetscReal Radius(const PetscReal x[CSPH_DIM])
{
  (void)x;
  return 1.0;
}
static PetscReal Size(PetscReal V, PetscReal r)
{
#if CSPH_DIM == 2
  return PetscSqrtReal(V / r);
#else
  (void)r;
  return PetscCbrtReal(V);
#endif
}
static PetscReal Measure(const PetscReal x[CSPH_DIM])
{
  (void)x;
  return 1.0;
}
static const CsphScheme *PairScheme(const CsphScheme *configured)
{
  (void)configured;
  return &CsphSchemeCartesian;
}
static void AxisWeight(const CsphScheme *s, PetscReal zone, PetscReal blend, PetscInt n, CsphPart *p)
{
  (void)s;
  (void)zone;
  (void)blend;
  for (PetscInt i = 0; i < n; i++) p[i].beta = 0.0;
}
static void Sources(const CsphSourceCtx *ctx, PetscInt n, const CsphPart *p, PetscReal *F)
{
  (void)ctx;
  (void)n;
  (void)p;
  (void)F;
}
static void Mirror(PetscInt k, CsphPart *g)
{
  (void)k;
  (void)g;
}

static const CsphGeometry cartesian = {CSPH_DIM == 2 ? "planar" : "cartesian3d",
                                       1.0,
                                       PETSC_FALSE,
                                       Radius,
                                       Size,
                                       Measure,
                                       PairScheme,
                                       AxisWeight,
                                       Sources,
                                       Mirror};

PetscErrorCode CsphGeometryGet_Cartesian(void *obj)
{
  *(const CsphGeometry **)obj = &cartesian;
  return 0;
}
