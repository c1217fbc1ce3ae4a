/* Geometry: everything that distinguishes planar (x-y), axisymmetric (r-z, particles are tori)
   and, in a 3-D build, Cartesian x-y-z flow. The pair loop, the gradient pass and the solvers
   see only what these tables give them: the particle volume and radius in the records, the
   pair factor of the scheme, and the per-particle source terms (docs/method-notes.md 2-4).

   Axisymmetric (docs/method.md sec. 2-3): V = m/(2 pi rho), r = x[0], cross-section S = V/r,
   h = eta sqrt(S), the side r = 0 is the axis (mirror ghosts), and the hoop sources
       conservative schemes: d eps/dt += U^r/r,  dU^r/dt += P/(rho r)
       parshikov2000:        d eps/dt += U^r/r,  dE/dt   -= P U^r/(rho r)
   and for a solid (sigma = -P I + S, S_tt = -(S_rr + S_zz); docs/method-notes.md 11)
       conservative schemes: dU^r/dt += (P - S_tt)/(rho r)
       parshikov2000:        dU^r/dt += (S_rr - S_tt)/(rho r), dU^z/dt += S_rz/(rho r),
                             dE/dt += (-P U^r + S_rr U^r + S_rz U^z)/(rho r)
   blended with the near-axis weight beta (CsphAxisWeight). Planar: V = m/rho, r = 1, every
   scheme has the pair factor 2, no sources. */
#ifndef CSPH_GEOMETRY_H
#define CSPH_GEOMETRY_H
#include <csph/particles.h>
#include <csph/scheme.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct CsphGeometry CsphGeometry;

/* What the source terms read besides the records */
typedef struct {
  const CsphScheme      *scheme; /* as configured (conservative or not) */
  const CsphStateLayout *layout;
  PetscBool              exchange; /* the energy of the near-axis zone is exchanged by the pairs: no energy source */
  const PetscReal       *X;        /* the owned state rows (the stress of solids) */
} CsphSourceCtx;

struct CsphGeometry {
  const char *name;
  PetscReal   g;    /* V = m / (g rho): 2 pi for tori, 1 for Cartesian particles */
  PetscBool   axis; /* the side lo of coordinate 0 is an axis r = 0 */
  /* radius in pair factors and cross-sections: x[0] for tori, 1 otherwise */
  PetscReal (*radius)(const PetscReal x[CSPH_DIM]);
  /* linear size of a particle of volume V at radius r: h = eta size (2-D: sqrt(V/r)) */
  PetscReal (*size)(PetscReal V, PetscReal r);
  /* volume per unit lattice measure at x (2 pi r for a torus of unit cross-section, 1 otherwise):
     a lattice point of cross-section (3-D: volume) A at x has mass rho A measure(x) */
  PetscReal (*measure)(const PetscReal x[CSPH_DIM]);
  /* the pair factor actually used for a configured scheme (planar: every scheme is K = 2) */
  const CsphScheme *(*pair_scheme)(const CsphScheme *configured);
  /* near-axis weight beta of the parshikov2000 scheme for n records (0 without an axis) */
  void (*axis_weight)(const CsphScheme *configured, PetscReal zone, PetscReal blend, PetscInt n, CsphPart *p);
  /* per-particle source terms added to F for the n owned records (rows of F by p->src) */
  void (*sources)(const CsphSourceCtx *ctx, PetscInt n, const CsphPart *p, PetscReal *F);
  /* volume and radius of a mirror ghost g of the record src across coordinate k */
  void (*mirror)(PetscInt k, CsphPart *g);
};

PETSC_EXTERN PetscFunctionList CsphGeometryList;
PETSC_EXTERN PetscErrorCode    CsphGeometryRegisterAll(void);
PETSC_EXTERN PetscErrorCode    CsphGeometryFromName(MPI_Comm comm, const char *name, const CsphGeometry **g);
/* The registered tables (one file each in src/geometry/) */
PETSC_EXTERN PetscErrorCode CsphGeometryGet_Cartesian(void *g); /* g: const CsphGeometry ** */
PETSC_EXTERN PetscErrorCode CsphGeometryGet_Axisymmetric(void *g);

/* Weight of the parshikov2000 scheme for a particle at radius r with smoothing length h:
   1 inside r < zone h, 0 beyond (zone + blend) h, smooth (C1) in between. */
static inline PetscReal CsphAxisWeight(PetscReal r, PetscReal h, PetscReal zone, PetscReal blend)
{
  PetscReal s = (r - zone * h) / (blend * h);
  if (s <= 0.0) return 1.0;
  if (s >= 1.0) return 0.0;
  return 1.0 - s * s * (3.0 - 2.0 * s);
}

#ifdef __cplusplus
}
#endif
#endif
