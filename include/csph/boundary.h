/* Domain boundaries. Each side of the box [lo, hi] is open (none), a free-slip mirror wall or
   periodic. In axisymmetric geometry the side r = 0 is the axis: a mirror (ghosts at -r with
   U^r reversed, docs/method.md sec. 4). Periodic images come through the halo; mirror ghosts are made
   per RHS from owned and halo particles. */
#ifndef CSPH_BOUNDARY_H
#define CSPH_BOUNDARY_H
#include <csph/geometry.h>
#ifdef __cplusplus
extern "C" {
#endif

/* wall: a rigid free-slip wall (mirror ghosts); noslip: a rigid wall that also stops the tangential
   motion (ghosts with the whole velocity reversed: the shear contact then has U_t* = 0);
   symmetry: the mirror of a wall that also carries tension, as the axis does (a plane of
   symmetry of the body: a quarter of a 3-D bar is the whole bar only if its halves may pull on
   each other across the plane; a wall lets a solid leave it instead) */
typedef enum {
  CSPH_BC_NONE     = 0,
  CSPH_BC_WALL     = 1,
  CSPH_BC_PERIODIC = 2,
  CSPH_BC_AXIS     = 3,
  CSPH_BC_NOSLIP   = 4,
  CSPH_BC_SYMMETRY = 5
} CsphBCType;
PETSC_EXTERN const char *CsphBCNames[];

typedef struct {
  PetscBool  set; /* a box was given */
  PetscReal  lo[CSPH_DIM], hi[CSPH_DIM];
  CsphBCType bc[CSPH_DIM][2]; /* [dim][0 = lo, 1 = hi] */
} CsphDomain;

static inline PetscBool CsphDomainPeriodic(const CsphDomain *d, PetscInt dim)
{
  return d->bc[dim][0] == CSPH_BC_PERIODIC ? PETSC_TRUE : PETSC_FALSE;
}
static inline PetscBool CsphDomainMirror(const CsphDomain *d, PetscInt dim, PetscInt side)
{
  const CsphBCType b = d->bc[dim][side];
  return (b == CSPH_BC_WALL || b == CSPH_BC_AXIS || b == CSPH_BC_NOSLIP || b == CSPH_BC_SYMMETRY) ? PETSC_TRUE
                                                                                                  : PETSC_FALSE;
}

/* a rigid wall (wall, noslip): it pushes and never pulls; the axis and a symmetry plane mirror the
   body itself and carry tension */
static inline PetscBool CsphBCRigid(CsphBCType b)
{
  return (b == CSPH_BC_WALL || b == CSPH_BC_NOSLIP) ? PETSC_TRUE : PETSC_FALSE;
}

/* -csph_domain and -csph_bc_*; the axis side comes from the geometry */
PETSC_EXTERN PetscErrorCode CsphDomainSetFromOptions(MPI_Comm comm, const CsphGeometry *geom, CsphDomain *d);

/* The particle records of one RHS: owned [0, nown), halo [nown, nown + nhalo), mirror ghosts
   after, with their sort keys; a mirror ghost knows its source and the reflected coordinate. */
typedef struct {
  PetscInt    nown, nhalo, nmirror, n, cap;
  CsphPart   *p;
  PetscInt64 *key;  /* (id, image code, mirror kind): orders cells the same way on every rank */
  PetscInt   *msrc; /* per mirror ghost: its source index */
  PetscInt   *mdim; /* per mirror ghost: the reflected coordinate */
  PetscInt   *mbc;  /* per mirror ghost: the boundary it mirrors (CsphBCType) */
} CsphRecords;

PETSC_EXTERN PetscErrorCode CsphRecordsReserve(CsphRecords *r, PetscInt n);
PETSC_EXTERN PetscErrorCode CsphRecordsDestroy(CsphRecords *r);

/* Key of record with this id and periodic image code, before mirrors */
#define CSPH_MIRROR_KINDS (1 << CSPH_DIM)
#define CSPH_IMAGE_CODES  (CSPH_DIM == 2 ? 64 : 512)
static inline PetscInt64 CsphRecordKey(PetscInt id, PetscInt code)
{
  return CSPH_MIRROR_KINDS * (CSPH_IMAGE_CODES * (PetscInt64)id + code);
}

/* Mirror ghosts of owned and halo records (and of earlier mirrors, for corners) that a particle can
   reach across a wall or the axis: a record of smoothing length h within support (h + hmax)/2 of it
   (its image is at least that far from every particle: a pair's distance across a wall is the sum
   of the two distances to it). Position reflected, vectors by their parity, geometry's volume rule. */
PETSC_EXTERN PetscErrorCode CsphAddMirrors(const CsphDomain *d, const CsphGeometry *geom, const CsphStateLayout *L,
                                           PetscReal support, PetscReal hmax, CsphRecords *r);

#ifdef __cplusplus
}
#endif
#endif
