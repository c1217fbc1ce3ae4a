#include <csph/neighbours.h>

PetscErrorCode CsphCellListBuild(CsphCellList *cl, PetscInt n, const PetscReal *x, PetscInt stride, PetscReal size,
                                 const PetscInt64 *key)
{
  PetscReal  lo[CSPH_DIM], hi[CSPH_DIM];
  PetscInt   ncell = 1;
  PetscInt64 cells = 1;

  PetscFunctionBegin;
  for (int d = 0; d < CSPH_DIM; d++) {
    lo[d] = PETSC_MAX_REAL;
    hi[d] = PETSC_MIN_REAL;
  }
  for (PetscInt i = 0; i < n; i++) {
    for (int d = 0; d < CSPH_DIM; d++) {
      PetscReal v = x[i * stride + d];
      lo[d]       = PetscMin(lo[d], v);
      hi[d]       = PetscMax(hi[d], v);
    }
  }
  if (n == 0)
    for (int d = 0; d < CSPH_DIM; d++) lo[d] = hi[d] = 0;
  if (!(size > 0)) size = 1.0;
  cl->size = size;
  for (int d = 0; d < CSPH_DIM; d++) {
    const PetscReal nd = PetscFloorReal((hi[d] - PetscFloorReal(lo[d] / size) * size) / size) + 1;
    /* particles spread over more than 1e8 kernel supports: no list of cells can hold that */
    PetscCheck(nd < 1e8 && cells * nd < 1e8, PETSC_COMM_SELF, PETSC_ERR_SUP,
               "cell list: the particles span %g kernel supports (%g); cap the smoothing length with -csph_h_max or "
               "check the scene",
               (double)nd, (double)size);
    cells *= (PetscInt64)nd;
    cl->lo[d] = PetscFloorReal(lo[d] / size) * size; /* anchored: the same cells on every rank */
    cl->nc[d] = (PetscInt)((hi[d] - cl->lo[d]) / size) + 1;
    ncell *= cl->nc[d];
  }
  if (ncell + 1 > cl->cap_cells) {
    PetscCall(PetscFree(cl->start));
    cl->cap_cells = 2 * (ncell + 1);
    PetscCall(PetscMalloc1(cl->cap_cells, &cl->start));
  }
  if (n > cl->cap_n) {
    PetscCall(PetscFree2(cl->order, cl->cell));
    cl->cap_n = n + n / 8 + 64;
    PetscCall(PetscMalloc2(cl->cap_n, &cl->order, cl->cap_n, &cl->cell));
  }
  /* counting sort by cell: stable, so equal inputs give equal orders */
  PetscCall(PetscArrayzero(cl->start, ncell + 1));
  for (PetscInt i = 0; i < n; i++) {
    PetscInt c = 0;
    for (int d = CSPH_DIM - 1; d >= 0; d--) {
      PetscInt k = (PetscInt)((x[i * stride + d] - cl->lo[d]) / size);
      c          = c * cl->nc[d] + PetscMin(k, cl->nc[d] - 1);
    }
    cl->cell[i] = c;
    cl->start[c + 1]++;
  }
  for (PetscInt c = 0; c < ncell; c++) cl->start[c + 1] += cl->start[c];
  for (PetscInt i = 0; i < n; i++) cl->order[cl->start[cl->cell[i]]++] = i;
  for (PetscInt c = ncell; c > 0; c--) cl->start[c] = cl->start[c - 1];
  cl->start[0] = 0;
  if (key) { /* insertion sort of each (small) cell by key */
    for (PetscInt c = 0; c < ncell; c++) {
      for (PetscInt i = cl->start[c] + 1; i < cl->start[c + 1]; i++) {
        PetscInt v = cl->order[i], j = i - 1;
        while (j >= cl->start[c] && key[cl->order[j]] > key[v]) {
          cl->order[j + 1] = cl->order[j];
          j--;
        }
        cl->order[j + 1] = v;
      }
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphCellListLarge(CsphCellList *cl, PetscInt n, const PetscReal *h, PetscInt stride, PetscReal hlarge)
{
  PetscFunctionBegin;
  cl->hlarge = hlarge;
  cl->nlarge = 0;
  for (PetscInt k = 0; k < n; k++)
    if (h[k * stride] > hlarge) {
      if (cl->nlarge == cl->cap_large) {
        PetscInt *l;
        cl->cap_large = 2 * cl->cap_large + 64;
        PetscCall(PetscMalloc1(cl->cap_large, &l));
        if (cl->nlarge) PetscCall(PetscArraycpy(l, cl->large, cl->nlarge));
        PetscCall(PetscFree(cl->large));
        cl->large = l;
      }
      cl->large[cl->nlarge++] = k;
    }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphCellListDestroy(CsphCellList *cl)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(cl->large));
  cl->cap_large = cl->nlarge = 0;
  PetscCall(PetscFree(cl->start));
  PetscCall(PetscFree2(cl->order, cl->cell));
  cl->cap_cells = cl->cap_n = 0;
  PetscFunctionReturn(0);
}
