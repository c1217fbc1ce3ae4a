/* Contact-SPH schemes of method.md eqs. 12-14 and the geometry they run in.

   For a pair (a, b) every scheme computes the contact solution (P*, U*) once and adds, with
   c_a = V_b K_a(r_a, r_b) W'_ab / h_ab and V_b = m_b / (g rho_b) (g = 2 pi axisymmetric, 1 planar):
       d eps_a/dt -= c_a (U* - U^R_a)
       d U_a/dt   -= (c_a / rho_a) P* e_ab
       d E_a/dt   += (c_a / rho_a) P* U*
   K is the scheme's pair factor (method.md table): 2/sqrt(r_a r_b) geometric,
   4/(r_a + r_b) arithmetic, (r_a + r_b)/(r_a r_b) harmonic, 2/r_b parshikov2000, and 2 in
   planar geometry. A symmetric K makes m_a c_a/rho_a = m_b c_b/rho_b, so total momentum and
   total energy are conserved pair by pair. Per-particle source terms (geometry):
       conservative: d eps/dt += U^r/r,  dU^r/dt += P/(rho r)
       parshikov2000: d eps/dt += U^r/r,  dE/dt   -= P U^r/(rho r)
   Near the axis a conservative scheme is blended into parshikov2000 with weight beta_a
   (docs/method-notes.md). */
#ifndef CSPH_SCHEME_H
#define CSPH_SCHEME_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef enum { CSPH_GEOM_PLANAR = 0, CSPH_GEOM_AXISYMMETRIC = 1 } CsphGeometry;
PETSC_EXTERN const char *CsphGeometryNames[];

typedef PetscReal (*CsphPairFactorFn)(PetscReal ra, PetscReal rb);

typedef struct {
  const char      *name;
  CsphPairFactorFn K;            /* pair factor K_a(r_a, r_b) seen by particle a */
  PetscBool        conservative; /* K symmetric, hoop term in dU (conditions 1 and 2) */
} CsphScheme;

PETSC_EXTERN PetscErrorCode CsphSchemeFromName(const char *name, CsphScheme *s);
PETSC_EXTERN const char    *CsphSchemeNames[];
/* Planar geometry: every scheme reduces to K = 2 with no sources. */
PETSC_EXTERN const CsphScheme CsphSchemePlanar;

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
