/* Work arrays of the RHS: owned, halo and mirror-ghost particles side by side. */
#include <csph/sim.h>
#include <string.h>

#define GROW(p, nold, nnew) \
  do { \
    void *q_; \
    PetscCall(PetscMalloc(sizeof(*(p)) * (size_t)(nnew), &q_)); \
    if (nold && (p)) PetscCall(PetscMemcpy(q_, (p), sizeof(*(p)) * (size_t)(nold))); \
    PetscCall(PetscFree(p)); \
    (p) = q_; \
  } while (0)

PetscErrorCode CsphWorkReserve(CsphWork *w, PetscInt n)
{
  PetscInt old = w->cap, cap;

  PetscFunctionBegin;
  if (n <= w->cap) PetscFunctionReturn(0);
  cap = n + n / 8 + 64; /* modest headroom: halo and mirror counts change little between steps */
  {
    PetscReal *st;
    PetscCall(PetscMalloc1((size_t)cap * CSPH_NSTATE, &st));
    if (old) PetscCall(PetscArraycpy(st, w->st, (size_t)old * CSPH_NSTATE));
    PetscCall(PetscFree(w->st));
    w->st = st;
  }
  GROW(w->mass, old, cap);
  GROW(w->rho0, old, cap);
  GROW(w->mat, old, cap);
  GROW(w->id, old, cap);
  GROW(w->key, old, cap);
  GROW(w->msrc, old, cap);
  GROW(w->mdim, old, cap);
  GROW(w->rho, old, cap);
  GROW(w->e, old, cap);
  GROW(w->P, old, cap);
  GROW(w->c, old, cap);
  GROW(w->pu, old, cap);
  GROW(w->ps, old, cap);
  GROW(w->acc, old, cap);
  GROW(w->matidx, old, cap);
  w->cap = cap;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphWorkDestroy(CsphWork *w)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(w->st));
  PetscCall(PetscFree(w->mass));
  PetscCall(PetscFree(w->rho0));
  PetscCall(PetscFree(w->mat));
  PetscCall(PetscFree(w->id));
  PetscCall(PetscFree(w->key));
  PetscCall(PetscFree(w->msrc));
  PetscCall(PetscFree(w->mdim));
  PetscCall(PetscFree(w->gu));
  PetscCall(PetscFree(w->gs));
  PetscCall(PetscFree(w->rho));
  PetscCall(PetscFree(w->e));
  PetscCall(PetscFree(w->P));
  PetscCall(PetscFree(w->c));
  PetscCall(PetscFree(w->pu));
  PetscCall(PetscFree(w->ps));
  PetscCall(PetscFree(w->acc));
  PetscCall(PetscFree(w->matidx));
  PetscCall(CsphCellListDestroy(&w->cl));
  w->cap = 0;
  PetscFunctionReturn(0);
}
