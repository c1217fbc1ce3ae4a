/* Contact-SPH schemes of docs/method.md eqs. 12-14: the pair factor K of the conservative family.

   For a pair (a, b) every scheme computes the contact solution (P*, U*) once and adds, with
   c_a = V_b K_a(r_a, r_b) W'_ab / h_ab and V_b = m_b / (g rho_b) (g = 2 pi axisymmetric, 1 planar):
       d eps_a/dt -= c_a (U* - U^R_a)
       d U_a/dt   -= (c_a / rho_a) P* e_ab
       d E_a/dt   += (c_a / rho_a) P* U*
   K is the scheme's pair factor (docs/method.md table): 2/sqrt(r_a r_b) geometric,
   4/(r_a + r_b) arithmetic, (r_a + r_b)/(r_a r_b) harmonic, 2/r_b parshikov2000, and 2 in
   Cartesian geometry. A symmetric K makes m_a c_a/rho_a = m_b c_b/rho_b, so total momentum and
   total energy are conserved pair by pair. The geometry's source terms complete the scheme
   (include/csph/geometry.h). */
#ifndef CSPH_SCHEME_H
#define CSPH_SCHEME_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef PetscReal (*CsphPairFactorFn)(PetscReal ra, PetscReal rb);

typedef struct {
  const char      *name;
  CsphPairFactorFn K;            /* pair factor K_a(r_a, r_b) seen by particle a */
  PetscBool        conservative; /* K symmetric, hoop term in dU (conditions 1 and 2) */
} CsphScheme;

PETSC_EXTERN PetscFunctionList CsphSchemeList;
PETSC_EXTERN PetscErrorCode    CsphSchemeRegisterAll(void);
PETSC_EXTERN PetscErrorCode    CsphSchemeFromName(MPI_Comm comm, const char *name, CsphScheme *s);
/* Cartesian geometry: every scheme reduces to K = 2 with no sources. */
PETSC_EXTERN const CsphScheme CsphSchemeCartesian;

#ifdef __cplusplus
}
#endif
#endif
