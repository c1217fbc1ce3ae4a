/* Cell lists: O(N) neighbour search. Particles are binned into cubic cells of side >= the
   largest kernel support and sorted by cell (counting sort), so the pair loop walks memory in
   order and visits each pair once through a half stencil. */
#ifndef CSPH_NEIGHBOURS_H
#define CSPH_NEIGHBOURS_H
#include <csph/dim.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  PetscReal lo[CSPH_DIM], size;
  PetscInt  nc[CSPH_DIM];
  PetscInt *start; /* ncell + 1 offsets into the sorted order */
  PetscInt *order; /* sorted position -> original index */
  PetscInt *cell;  /* original index -> cell (work) */
  PetscInt  cap_cells, cap_n;
  /* records whose h exceeds hlarge are visited apart (CsphCellWalk): the cells are sized for the
     others, so a few particles of a large h (near vacuum) do not make the search O(N^2) */
  PetscReal hlarge;
  PetscInt  nlarge, cap_large;
  PetscInt *large; /* their sorted positions, ascending */
  /* the pairs within the support, in walk order, found once per RHS (CsphCellListPairs) and
     read by every pass: the candidate test over the cells (in 3-D about seven candidates per
     pair) is paid once, on a compact copy of the positions, instead of in each pass */
  PetscInt   npair, cap_pair, cap_pt;
  PetscInt  *pair; /* 2 npair sorted record indices (i, j) */
  PetscReal *pt;   /* work: x and h of each sorted record, and 1 for a ghost */
} CsphCellList;

/* Bins n points (x[i*stride + d]) into cells of side `size` on a grid anchored at the origin,
   and orders each cell by key (when given). With the same keys on every rank, the pair loop
   then visits every particle's pairs in the same order on any number of ranks, so results do
   not depend on the decomposition, not even in round-off. */
PETSC_EXTERN PetscErrorCode CsphCellListBuild(CsphCellList *cl, PetscInt n, const PetscReal *x, PetscInt stride,
                                              PetscReal size, const PetscInt64 *key);
PETSC_EXTERN PetscErrorCode CsphCellListDestroy(CsphCellList *cl);
/* Marks the sorted records (h[k * stride], k < n) with h > hlarge as large. */
PETSC_EXTERN PetscErrorCode CsphCellListLarge(CsphCellList *cl, PetscInt n, const PetscReal *h, PetscInt stride,
                                              PetscReal hlarge);

#ifdef __cplusplus
}
#endif
#endif
