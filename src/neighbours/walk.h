/* Private: the pair visit shared by every pair pass. Calls fn for each pair (i, j) of the
   cell-sorted records within the kernel support, once, in the order of the pair list. fn is a
   compile-time constant at every call site, so the compiler inlines it. */
#ifndef CSPH_NEIGHBOURS_WALK_H
#define CSPH_NEIGHBOURS_WALK_H
#include <csph/neighbours.h>
#include <csph/particles.h>

typedef void (*CsphPairFn)(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab,
                           void *ctx);

/* The pair list of the cell list (CsphCellListPairs): the n cell-sorted records ps, owned those
   with src < nown. Every pair within the kernel support once, none of two ghosts; the order is
   the walk's (src/neighbours/celllist.c), the same on every rank. */
PETSC_EXTERN PetscErrorCode CsphCellListPairs(CsphCellList *cl, PetscInt n, const CsphPart *ps, PetscInt nown);

/* Every pair of the list, with dx = x_i - x_j, r2 = |dx|^2 and hab = (h_i + h_j)/2 */
static inline void CsphCellWalk(const CsphCellList *cl, const CsphPart *ps, CsphPairFn fn, void *ctx)
{
  for (PetscInt q = 0; q < cl->npair; q++) {
    const PetscInt  i = cl->pair[2 * q], j = cl->pair[2 * q + 1];
    const CsphPart *a = &ps[i], *b = &ps[j];
    PetscReal       dx[CSPH_DIM];
    for (int d = 0; d < CSPH_DIM; d++) dx[d] = a->x[d] - b->x[d];
    fn(i, j, dx, CsphDot(dx, dx), 0.5 * (a->h + b->h), ctx);
  }
}
#endif
