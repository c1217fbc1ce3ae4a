/* Scenes: bodies (rectangles and disks in the x-y or r-z plane) filled with particles on a
   lattice, each with its material and initial state, read from the options database
   (cases/NAME.opts). */
#ifndef CSPH_SCENE_H
#define CSPH_SCENE_H
#include <csph/boundary.h>
#include <csph/material.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_MAX_BODIES 32

/* rect: a box; disk: a disk (3-D: a ball), or its part inside a box when one is given; cylinder (3-D): the part of a
   box within radius of a line along z through centre x,y (a whole cylinder, or a quarter of one with its axis on a box
   edge) */
typedef enum { CSPH_SHAPE_RECT = 0, CSPH_SHAPE_DISK = 1, CSPH_SHAPE_CYLINDER = 2 } CsphShape;
typedef enum { CSPH_LATTICE_SQUARE = 0, CSPH_LATTICE_HEX = 1 } CsphLattice;
PETSC_EXTERN const char *CsphShapeNames[];
PETSC_EXTERN const char *CsphLatticeNames[];

typedef struct {
  CsphShape shape;
  PetscReal box[2 * CSPH_DIM]; /* rect, cylinder: x0, x1, y0, y1 (, z0, z1) */
  PetscReal centre[CSPH_DIM];  /* disk; cylinder: x, y of its axis */
  PetscReal radius;
  PetscInt  material;  /* index into the scene's materials */
  PetscReal rho, p, e; /* p or e given; the other from the EOS */
  PetscBool p_given;
  PetscReal vel[CSPH_DIM];
  PetscReal dx;                         /* particle spacing of this body */
  PetscReal wave[2];                    /* plane acoustic wave along x: relative amplitude, wavelength (0: none) */
  PetscReal radial[2];                  /* radial velocity U_r += v R / r: v, R (0: none) */
  PetscReal pulse[4];                   /* velocity pulse along x: amplitude, centre, width, component */
  PetscReal mode[3];                    /* standing velocity mode along x: amplitude, wavelength, component */
  PetscInt  ncut, cut[CSPH_MAX_BODIES]; /* earlier bodies cut out of this one (a gas around a disk) */
  PetscBool clip;                       /* disk: only its part inside box */
  PetscReal grade[5]; /* graded lattice (2-D): centre x, y, radius R0 (0: none); round shells to R1, square from R2 */
} CsphBody;

typedef struct {
  PetscInt    nbody;
  CsphBody    body[CSPH_MAX_BODIES];
  PetscReal   dx;
  CsphLattice lattice;
} CsphScene;

PETSC_EXTERN PetscErrorCode CsphSceneSetFromOptions(MPI_Comm comm, const CsphGeometry *geom, const CsphMaterials *mats,
                                                    CsphScene *sc);
/* Fills the (empty) swarm: every rank runs the deterministic lattice and keeps a contiguous
   block of global ids; the first decomposition then moves particles to their owners. */
PETSC_EXTERN PetscErrorCode CsphSceneGenerate(MPI_Comm comm, const CsphScene *sc, const CsphGeometry *geom,
                                              const CsphMaterials *mats, const CsphDomain *dom, CsphParticles *P);
/* Reference scales of the scene (smallest spacing, largest c + |U|, largest rho c^2) */
PETSC_EXTERN void CsphSceneScales(const CsphScene *sc, const CsphMaterials *mats, CsphScales *s);

/* Lattice points of a body: (DIM coordinates, measure) per point */
PETSC_EXTERN PetscErrorCode CsphBodyLattice(const CsphBody *b, CsphLattice lat, PetscInt *n, PetscReal **pts);
PETSC_EXTERN PetscBool      CsphBodiesOverlap(const CsphBody *a, const CsphBody *b);
PETSC_EXTERN PetscBool      CsphBodyContains(const CsphBody *b, const PetscReal x[CSPH_DIM]);

#ifdef __cplusplus
}
#endif
#endif
