/* Domain boundaries. Each side of the box [lo, hi] is open (none), a free-slip mirror wall or
   periodic. In axisymmetric geometry the side r = 0 is the axis: a mirror (ghosts at -r with
   U^r reversed, method.md sec. 4). Periodic images come through the halo; mirror ghosts are made
   per RHS from owned and halo particles. */
#ifndef CSPH_BOUNDARY_H
#define CSPH_BOUNDARY_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef enum { CSPH_BC_NONE = 0, CSPH_BC_WALL = 1, CSPH_BC_PERIODIC = 2, CSPH_BC_AXIS = 3 } CsphBCType;
PETSC_EXTERN const char *CsphBCNames[];

typedef struct {
  PetscBool  set;          /* a box was given */
  PetscReal  lo[2], hi[2];
  CsphBCType bc[2][2];     /* [dim][0 = lo, 1 = hi] */
} CsphDomain;

static inline PetscBool CsphDomainPeriodic(const CsphDomain *d, PetscInt dim) { return d->bc[dim][0] == CSPH_BC_PERIODIC ? PETSC_TRUE : PETSC_FALSE; }
static inline PetscBool CsphDomainMirror(const CsphDomain *d, PetscInt dim, PetscInt side) { return (d->bc[dim][side] == CSPH_BC_WALL || d->bc[dim][side] == CSPH_BC_AXIS) ? PETSC_TRUE : PETSC_FALSE; }

#ifdef __cplusplus
}
#endif
#endif
