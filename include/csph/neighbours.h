/* Cell lists: O(N) neighbour search. Particles are binned into cubic cells of side >= the
   largest kernel support and sorted by cell (counting sort), so the pair loop walks memory in
   order and visits each pair once through a half stencil. */
#ifndef CSPH_NEIGHBOURS_H
#define CSPH_NEIGHBOURS_H
#include <csph/dim.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_MAX_LEVELS 12

typedef struct CsphCellList CsphCellList;
struct CsphCellList {
  PetscReal size;
  PetscInt  k0[CSPH_DIM], nc[CSPH_DIM]; /* cells k0 .. k0 + nc - 1 of the global grid of this size */
  PetscInt *start;                      /* ncell + 1 offsets into the sorted order */
  PetscInt *order;                      /* sorted position -> original index */
  PetscInt *cell;                       /* original index -> cell (work) */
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
  /* levels of h (CsphCellListBuildLevels): when the smoothing lengths span more than a factor 4,
     the records are sorted by level (h within a factor 2: hmax 2^-(l+1) < h <= hmax 2^-l, the last
     level taking the rest), each level on its own grid of cells sized for its h, so a graded
     lattice or a few particles of a large h keep the search O(N) (none is "large" then) */
  PetscInt      nlev;
  PetscInt      off[CSPH_MAX_LEVELS + 1]; /* sorted records of level l: [off[l], off[l+1]) */
  PetscReal     hlev[CSPH_MAX_LEVELS];    /* the largest h level l may hold */
  CsphCellList *lev;                      /* its grid (of its records, positions relative to off[l]) */
  PetscInt      cap_work;
  PetscReal    *wx;   /* work: positions of one level */
  PetscInt64   *wkey; /* work: keys of one level */
  PetscInt     *widx; /* work: record of each position of one level */
};

/* Bins n points (x[i*stride + d]) into cells of side `size` on a grid anchored at the origin,
   and orders each cell by key (when given). With the same keys on every rank, the pair loop
   then visits every particle's pairs in the same order on any number of ranks, so results do
   not depend on the decomposition, not even in round-off. */
PETSC_EXTERN PetscErrorCode CsphCellListBuild(CsphCellList *cl, PetscInt n, const PetscReal *x, PetscInt stride,
                                              PetscReal size, const PetscInt64 *key);
PETSC_EXTERN PetscErrorCode CsphCellListDestroy(CsphCellList *cl);
/* Sorts n records (x[i*stride + d], h[i*stride], keys) by level of h, then by cell of their
   level's grid (cells of side support hmax 2^-l, anchored at the origin, each ordered by key). */
PETSC_EXTERN PetscErrorCode CsphCellListBuildLevels(CsphCellList *cl, PetscInt n, const PetscReal *x,
                                                    const PetscReal *h, PetscInt stride, PetscReal support,
                                                    PetscReal hmax, PetscInt nlev, const PetscInt64 *key);
/* Marks the sorted records (h[k * stride], k < n) with h > hlarge as large. */
PETSC_EXTERN PetscErrorCode CsphCellListLarge(CsphCellList *cl, PetscInt n, const PetscReal *h, PetscInt stride,
                                              PetscReal hlarge);

#ifdef __cplusplus
}
#endif
#endif
