/* Cell lists: O(N) neighbour search. Particles are binned into square cells of side >= the
   largest kernel support and sorted by cell (counting sort), so the pair loop walks memory in
   order and visits each pair once through a half stencil. */
#ifndef CSPH_NEIGHBOURS_H
#define CSPH_NEIGHBOURS_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  PetscReal lo[2], size;
  PetscInt  nc[2];
  PetscInt *start; /* ncell + 1 offsets into the sorted order */
  PetscInt *order; /* sorted position -> original index */
  PetscInt *cell;  /* original index -> cell (work) */
  PetscInt  cap_cells, cap_n;
} CsphCellList;

/* Bins n points (x[i*stride], x[i*stride+1]) into cells of side >= size. */
PETSC_EXTERN PetscErrorCode CsphCellListBuild(CsphCellList *cl, PetscInt n, const PetscReal *x, PetscInt stride, PetscReal size);
PETSC_EXTERN PetscErrorCode CsphCellListDestroy(CsphCellList *cl);

#ifdef __cplusplus
}
#endif
#endif
