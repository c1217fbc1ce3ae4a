/* The field table (include/csph/fields.h) and the state layout (include/csph/state.h). */
#include <csph/derive.h>
#include <stddef.h>

const char *CsphEnergyNames[] = {"total", "internal", "dual", NULL};

/* name, components, memory type, file type, source, where, flags, mirror parity */
const CsphField CsphFields[] = {
  {"state", CSPH_NCOMP_STATE, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_SWARM, 0,
   CSPH_FIELD_F_STATE | CSPH_FIELD_F_CHECKPOINT, CSPH_PARITY_STATE},
  {"mass", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_SWARM, 0,
   CSPH_FIELD_F_HALO | CSPH_FIELD_F_CHECKPOINT | CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_SCALAR},
  {"rho0", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_SWARM, 0, CSPH_FIELD_F_HALO | CSPH_FIELD_F_CHECKPOINT,
   CSPH_PARITY_SCALAR},
  {"material", 1, PETSC_INT, CSPH_H5_INT32, CSPH_AT_SWARM, 0,
   CSPH_FIELD_F_HALO | CSPH_FIELD_F_CHECKPOINT | CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_SCALAR},
  {"id", 1, PETSC_INT, CSPH_H5_INT64, CSPH_AT_SWARM, 0,
   CSPH_FIELD_F_HALO | CSPH_FIELD_F_CHECKPOINT | CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_SCALAR},
  {"light_time", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_SWARM, 0, CSPH_FIELD_F_HALO | CSPH_FIELD_F_CHECKPOINT,
   CSPH_PARITY_SCALAR},
  {"position", CSPH_NCOMP_DIM, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_STATE, 0, CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_VECTOR},
  {"velocity", CSPH_NCOMP_DIM, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_STATE, 1, CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_VECTOR},
  {"density", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_VIEW, offsetof(CsphView, rho), CSPH_FIELD_F_SNAPSHOT,
   CSPH_PARITY_SCALAR},
  {"pressure", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_VIEW, offsetof(CsphView, P), CSPH_FIELD_F_SNAPSHOT,
   CSPH_PARITY_SCALAR},
  {"internal_energy", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_VIEW, offsetof(CsphView, e), CSPH_FIELD_F_SNAPSHOT,
   CSPH_PARITY_SCALAR},
  {"h", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_RECORD, offsetof(CsphPart, h), CSPH_FIELD_F_SNAPSHOT,
   CSPH_PARITY_SCALAR},
  {"density_error", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_VIEW, offsetof(CsphView, derr), CSPH_FIELD_F_SNAPSHOT,
   CSPH_PARITY_SCALAR},
  {"stress", CSPH_NSYM, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_STATE, 0, CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_SYMTENSOR},
  {"plastic_strain", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_STATE, 0, CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_SCALAR},
  {"compaction", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_STATE, 0, CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_SCALAR},
  {"stretch", CSPH_DIM *CSPH_DIM, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_STATE, 0, CSPH_FIELD_F_SNAPSHOT,
   CSPH_PARITY_TENSOR},
  {"von_mises", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_VIEW, offsetof(CsphView, vm),
   CSPH_FIELD_F_SNAPSHOT | CSPH_FIELD_F_SOLID, CSPH_PARITY_SCALAR},
  {"temperature", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_VIEW, offsetof(CsphView, T),
   CSPH_FIELD_F_SNAPSHOT | CSPH_FIELD_F_SOLID, CSPH_PARITY_SCALAR},
  {"burn_fraction", 1, PETSC_REAL, CSPH_H5_DOUBLE, CSPH_AT_VIEW, offsetof(CsphView, burn), CSPH_FIELD_F_SNAPSHOT,
   CSPH_PARITY_SCALAR},
  {"rank", 1, PETSC_INT, CSPH_H5_INT32, CSPH_AT_RANK, 0, CSPH_FIELD_F_SNAPSHOT, CSPH_PARITY_SCALAR},
};
const PetscInt CsphNFields = (PetscInt)(sizeof(CsphFields) / sizeof(CsphFields[0]));

const size_t CsphConstantsOffset[CSPH_NSWARMFIELDS] = {0,
                                                       offsetof(CsphConstants, mass),
                                                       offsetof(CsphConstants, rho0),
                                                       offsetof(CsphConstants, mat),
                                                       offsetof(CsphConstants, id),
                                                       offsetof(CsphConstants, tl)};

PetscErrorCode CsphConstantsReserve(CsphConstants *k, PetscInt n)
{
  PetscFunctionBegin;
  if (n <= k->cap) PetscFunctionReturn(0);
  PetscCall(CsphConstantsDestroy(k));
  k->cap = n + n / 8 + 64;
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS; f++)
    if (CsphConstantsOffset[f])
      PetscCall(PetscMalloc(CsphFieldBytes(&CsphFields[f]) * (size_t)k->cap, CsphConstantsArray(k, f)));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphConstantsDestroy(CsphConstants *k)
{
  PetscFunctionBegin;
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS; f++)
    if (CsphConstantsOffset[f]) PetscCall(PetscFree(*CsphConstantsArray(k, f)));
  k->cap = 0;
  PetscFunctionReturn(0);
}

size_t CsphFieldBytes(const CsphField *f)
{
  return f->type == PETSC_INT ? sizeof(PetscInt) : sizeof(PetscReal);
}

static void AddBlock(CsphStateLayout *L, const char *name, PetscInt n, CsphUnit unit, CsphParity parity,
                     PetscInt *offset)
{
  CsphStateBlock *b = &L->block[L->nblock++];
  b->name           = name;
  b->offset         = L->bs;
  b->n              = n;
  b->unit           = unit;
  b->parity         = parity;
  *offset           = L->bs;
  L->bs += n;
}

PetscErrorCode CsphStateLayoutSetUp(CsphStateLayout *L, CsphEnergyForm energy, const CsphStateNeeds *needs)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(L, sizeof(*L)));
  L->dim      = CSPH_DIM;
  L->energy   = energy;
  L->stress   = -1;
  L->plastic  = -1;
  L->eint     = -1;
  L->crush    = -1;
  L->stretch  = -1;
  L->dual_eta = 1e-3;
  AddBlock(L, "position", CSPH_DIM, CSPH_UNIT_LENGTH, CSPH_PARITY_VECTOR, &L->x);
  AddBlock(L, "velocity", CSPH_DIM, CSPH_UNIT_VELOCITY, CSPH_PARITY_VECTOR, &L->u);
  AddBlock(L, "eps", 1, CSPH_UNIT_STRAIN, CSPH_PARITY_SCALAR, &L->eps);
  AddBlock(L, "energy", 1, CSPH_UNIT_SPECIFIC_ENERGY, CSPH_PARITY_SCALAR, &L->E);
  if (energy == CSPH_ENERGY_DUAL)
    AddBlock(L, "internal_energy", 1, CSPH_UNIT_SPECIFIC_ENERGY, CSPH_PARITY_SCALAR, &L->eint);
  if (needs && needs->stress > 0) {
    AddBlock(L, "stress", needs->stress, CSPH_UNIT_STRESS, CSPH_PARITY_SYMTENSOR, &L->stress);
    L->nstress = needs->stress;
  }
  if (needs && needs->plastic) AddBlock(L, "plastic_strain", 1, CSPH_UNIT_STRAIN, CSPH_PARITY_SCALAR, &L->plastic);
  if (needs && needs->compaction) AddBlock(L, "compaction", 1, CSPH_UNIT_STRAIN, CSPH_PARITY_SCALAR, &L->crush);
  if (needs && needs->stretch)
    AddBlock(L, "stretch", CSPH_DIM * CSPH_DIM, CSPH_UNIT_STRAIN, CSPH_PARITY_TENSOR, &L->stretch);
  PetscFunctionReturn(0);
}

void CsphStateDualSync(const CsphStateLayout *L, PetscInt n, PetscReal *st)
{
  if (L->energy != CSPH_ENERGY_DUAL) return;
  for (PetscInt i = 0; i < n; i++) {
    PetscReal      *s  = &st[i * L->bs];
    const PetscReal eE = s[L->E] - CsphStateKinetic(L, s);
    if (eE >= L->dual_eta * s[L->E]) s[L->eint] = eE;
  }
}

PetscErrorCode CsphStateTolerances(const CsphStateLayout *L, const CsphScales *s, PetscReal atol, PetscReal rtol,
                                   Vec vatol, Vec vrtol)
{
  PetscReal  unit[CSPH_UNIT_NONE + 1], row[64];
  PetscInt   n;
  PetscReal *a, *r;

  PetscFunctionBegin;
  PetscCheck(L->bs <= 64, PETSC_COMM_SELF, PETSC_ERR_SUP, "state block size %" PetscInt_FMT " > 64", L->bs);
  unit[CSPH_UNIT_LENGTH]          = s->length;
  unit[CSPH_UNIT_VELOCITY]        = s->velocity;
  unit[CSPH_UNIT_STRAIN]          = 1.0;
  unit[CSPH_UNIT_SPECIFIC_ENERGY] = s->velocity * s->velocity;
  unit[CSPH_UNIT_STRESS]          = s->stress;
  unit[CSPH_UNIT_NONE]            = 1.0;
  for (PetscInt b = 0; b < L->nblock; b++)
    for (PetscInt k = 0; k < L->block[b].n; k++) row[L->block[b].offset + k] = atol * unit[L->block[b].unit];
  PetscCall(VecGetLocalSize(vatol, &n));
  PetscCall(VecGetArray(vatol, &a));
  PetscCall(VecGetArray(vrtol, &r));
  for (PetscInt i = 0; i < n; i++) {
    a[i] = row[i % L->bs];
    r[i] = rtol;
  }
  PetscCall(VecRestoreArray(vrtol, &r));
  PetscCall(VecRestoreArray(vatol, &a));
  PetscFunctionReturn(0);
}
