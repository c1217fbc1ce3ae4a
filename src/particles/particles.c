/* The swarm: its fields come from the table (src/particles/fields.c). */
#include <csph/particles.h>

PetscErrorCode CsphParticlesCreate(MPI_Comm comm, const CsphStateLayout *L, CsphParticles *p)
{
  PetscFunctionBegin;
  p->layout = *L;
  PetscCall(DMCreate(comm, &p->sw));
  PetscCall(DMSetType(p->sw, DMSWARM));
  PetscCall(DMSetDimension(p->sw, CSPH_DIM));
  PetscCall(DMSwarmSetType(p->sw, DMSWARM_BASIC));
  PetscCall(DMSwarmInitializeFieldRegister(p->sw));
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS; f++)
    PetscCall(DMSwarmRegisterPetscDatatypeField(p->sw, CsphFields[f].name, CsphFieldComponents(&CsphFields[f], L->bs),
                                                CsphFields[f].type));
  PetscCall(DMSwarmFinalizeFieldRegister(p->sw));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphParticlesDestroy(CsphParticles *p)
{
  PetscFunctionBegin;
  PetscCall(DMDestroy(&p->sw));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphParticlesGetFields(CsphParticles *p, void *f[CSPH_NSWARMFIELDS])
{
  PetscFunctionBegin;
  for (PetscInt k = 0; k < CSPH_NSWARMFIELDS; k++)
    PetscCall(DMSwarmGetField(p->sw, CsphFields[k].name, NULL, NULL, &f[k]));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphParticlesRestoreFields(CsphParticles *p, void *f[CSPH_NSWARMFIELDS])
{
  PetscFunctionBegin;
  for (PetscInt k = CSPH_NSWARMFIELDS - 1; k >= 0; k--)
    PetscCall(DMSwarmRestoreField(p->sw, CsphFields[k].name, NULL, NULL, &f[k]));
  PetscFunctionReturn(0);
}

/* Local particles in id order: the local layout (and so every local reduction, such as the
   error norm of an adaptive TS) is then a function of the decomposition alone, the same for an
   uninterrupted and a restarted run. */
PetscErrorCode CsphParticlesSortById(CsphParticles *p)
{
  PetscInt  n, *perm, *id;
  void     *f[CSPH_NSWARMFIELDS];
  char     *buf;
  PetscBool sorted = PETSC_TRUE;
  size_t    rowmax = 0;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(p->sw, &n));
  PetscCall(CsphParticlesGetFields(p, f));
  id = (PetscInt *)f[CSPH_FLD_ID];
  for (PetscInt i = 1; i < n && sorted; i++) sorted = (PetscBool)(id[i - 1] < id[i]);
  if (!sorted) {
    for (PetscInt k = 0; k < CSPH_NSWARMFIELDS; k++)
      rowmax = PetscMax(rowmax,
                        CsphFieldBytes(&CsphFields[k]) * (size_t)CsphFieldComponents(&CsphFields[k], p->layout.bs));
    PetscCall(PetscMalloc2(n + 1, &perm, rowmax * (size_t)n + 1, &buf));
    for (PetscInt i = 0; i < n; i++) perm[i] = i;
    PetscCall(PetscSortIntWithPermutation(n, id, perm));
    /* the id field last: the permutation was computed from it */
    for (PetscInt k = CSPH_NSWARMFIELDS - 1; k >= 0; k--) {
      const size_t row = CsphFieldBytes(&CsphFields[k]) * (size_t)CsphFieldComponents(&CsphFields[k], p->layout.bs);
      char        *v   = (char *)f[k];
      if (k == CSPH_FLD_ID) continue;
      for (PetscInt i = 0; i < n; i++) PetscCall(PetscMemcpy(buf + row * i, v + row * perm[i], row));
      PetscCall(PetscMemcpy(v, buf, row * n));
    }
    {
      const size_t row = sizeof(PetscInt);
      for (PetscInt i = 0; i < n; i++) PetscCall(PetscMemcpy(buf + row * i, (char *)id + row * perm[i], row));
      PetscCall(PetscMemcpy(id, buf, row * n));
    }
    PetscCall(PetscFree2(perm, buf));
  }
  PetscCall(CsphParticlesRestoreFields(p, f));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphParticlesMigrate(CsphParticles *p)
{
  PetscFunctionBegin;
  PetscCall(DMSwarmMigrate(p->sw, PETSC_TRUE));
  PetscCall(CsphParticlesSortById(p));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphParticlesGetConstants(CsphParticles *p, CsphConstants *k)
{
  PetscFunctionBegin;
  k->cap = 0; /* not an allocation of its own */
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS; f++)
    if (CsphConstantsOffset[f])
      PetscCall(DMSwarmGetField(p->sw, CsphFields[f].name, NULL, NULL, CsphConstantsArray(k, f)));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphParticlesRestoreConstants(CsphParticles *p, CsphConstants *k)
{
  PetscFunctionBegin;
  for (PetscInt f = CSPH_NSWARMFIELDS - 1; f >= 0; f--)
    if (CsphConstantsOffset[f])
      PetscCall(DMSwarmRestoreField(p->sw, CsphFields[f].name, NULL, NULL, CsphConstantsArray(k, f)));
  PetscFunctionReturn(0);
}
