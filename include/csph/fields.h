/* The per-particle fields, declared once. The table drives swarm registration, the sort by id
   after migration, the halo exchange of constants, checkpoints and snapshots (with the XDMF
   that ParaView reads), and says how each field changes under an axis or wall mirror. Adding a
   field is one line here (plus, for a derived field, where its values come from). */
#ifndef CSPH_FIELDS_H
#define CSPH_FIELDS_H
#include <csph/dim.h>
#ifdef __cplusplus
extern "C" {
#endif

/* How a field's components change under the mirror across coordinate k. */
typedef enum {
  CSPH_PARITY_SCALAR,    /* unchanged */
  CSPH_PARITY_VECTOR,    /* component k flips */
  CSPH_PARITY_SYMTENSOR, /* symmetric tensor (dim.h storage): components with one index k flip */
  CSPH_PARITY_TENSOR,    /* full dim x dim tensor, row major: G_ij flips when exactly one of i, j is k */
  CSPH_PARITY_STATE      /* the state row: per block (position, velocity vectors; the rest scalars) */
} CsphParity;

/* Where a field's values live. */
typedef enum {
  CSPH_AT_SWARM,  /* a DMSwarm field (stored, migrates with the particle) */
  CSPH_AT_STATE,  /* the state block of the field's name (absent blocks: the field is not written) */
  CSPH_AT_VIEW,   /* derived per snapshot, an array of CsphView: where = offsetof(CsphView, rho) */
  CSPH_AT_RECORD, /* derived per snapshot, a member of the pair record: where = offsetof(CsphPart, h) */
  CSPH_AT_RANK    /* the owning rank */
} CsphFieldSource;

enum {
  CSPH_FIELD_F_STATE      = 1 << 0, /* the TS state vector */
  CSPH_FIELD_F_HALO       = 1 << 1, /* constant during a step: sent to the halo once per decomposition */
  CSPH_FIELD_F_CHECKPOINT = 1 << 2,
  CSPH_FIELD_F_SNAPSHOT   = 1 << 3,
  CSPH_FIELD_F_SOLID      = 1 << 4 /* only in runs whose state carries stress */
};

/* Components: a number, or the state's block size / the dimension */
#define CSPH_NCOMP_STATE (-1)
#define CSPH_NCOMP_DIM   (-2)

/* Storage in HDF5 files */
typedef enum { CSPH_H5_DOUBLE, CSPH_H5_INT32, CSPH_H5_INT64 } CsphH5Type;

typedef struct {
  const char     *name; /* swarm field and dataset name */
  PetscInt        ncomp;
  PetscDataType   type; /* PETSC_REAL or PETSC_INT in memory */
  CsphH5Type      h5;
  CsphFieldSource source;
  PetscInt        where; /* CSPH_AT_STATE: block index; CSPH_AT_DERIVED: CsphDerivedField */
  unsigned        flags;
  CsphParity      parity;
} CsphField;

/* Derived per-particle quantities a snapshot can hold (CsphView in include/csph/derive.h). */
typedef enum {
  CSPH_DERIVED_DENSITY,
  CSPH_DERIVED_PRESSURE,
  CSPH_DERIVED_ENERGY,
  CSPH_DERIVED_H,
  CSPH_DERIVED_RANK
} CsphDerivedField;

/* The table and its length; the fields a swarm holds come first, in this order. */
PETSC_EXTERN const CsphField CsphFields[];
PETSC_EXTERN const PetscInt  CsphNFields;
enum {
  CSPH_FLD_STATE = 0,
  CSPH_FLD_MASS,
  CSPH_FLD_RHO0,
  CSPH_FLD_MATERIAL,
  CSPH_FLD_ID,
  CSPH_FLD_LIGHT,
  CSPH_NSWARMFIELDS
};

/* Components of a field in a run whose state has block size bs */
static inline PetscInt CsphFieldComponents(const CsphField *f, PetscInt bs)
{
  return f->ncomp == CSPH_NCOMP_STATE ? bs : (f->ncomp == CSPH_NCOMP_DIM ? CSPH_DIM : f->ncomp);
}

/* Mirror of n components of a field with parity p across coordinate k, in place. */
static inline void CsphParityReflect(CsphParity p, PetscInt k, PetscReal *v)
{
  switch (p) {
  case CSPH_PARITY_VECTOR: v[k] = -v[k]; break;
  case CSPH_PARITY_SYMTENSOR:
    for (int c = 0; c < CSPH_NSYM; c++)
      if ((CsphSymRow(c) == k) != (CsphSymCol(c) == k)) v[c] = -v[c];
    break;
  case CSPH_PARITY_TENSOR:
    for (int i = 0; i < CSPH_DIM; i++)
      for (int j = 0; j < CSPH_DIM; j++)
        if ((i == k) != (j == k)) v[i * CSPH_DIM + j] = -v[i * CSPH_DIM + j];
    break;
  default: break;
  }
}

#ifdef __cplusplus
}
#endif
#endif
