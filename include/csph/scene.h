/* Scenes: bodies (rectangles and disks in the x-y or r-z plane) filled with particles on a
   lattice, each with its material and initial state, read from the options database
   (cases/NAME.opts). */
#ifndef CSPH_SCENE_H
#define CSPH_SCENE_H
#include <petscsys.h>
#include <csph/eos.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_MAX_BODIES 32

typedef enum { CSPH_SHAPE_RECT = 0, CSPH_SHAPE_DISK = 1 } CsphShape;
typedef enum { CSPH_LATTICE_SQUARE = 0, CSPH_LATTICE_HEX = 1 } CsphLattice;
PETSC_EXTERN const char *CsphShapeNames[];
PETSC_EXTERN const char *CsphLatticeNames[];

typedef struct {
  CsphShape shape;
  PetscReal box[4];    /* rect: x0, x1, y0, y1 */
  PetscReal centre[2]; /* disk */
  PetscReal radius;
  PetscInt  material;  /* index into the scene's materials */
  PetscReal rho, p, e; /* p or e given; the other from the EOS */
  PetscBool p_given;
  PetscReal vel[2];
  PetscReal dx;        /* particle spacing of this body */
  PetscReal wave[2];   /* plane acoustic wave along x: relative amplitude, wavelength (0: none) */
  PetscInt  ncut, cut[CSPH_MAX_BODIES]; /* earlier bodies cut out of this one (a gas around a disk) */
} CsphBody;

typedef struct {
  PetscInt     nmat;
  CsphMaterial mat[CSPH_MAX_MATERIALS];
  PetscInt     nbody;
  CsphBody     body[CSPH_MAX_BODIES];
  PetscReal    dx;
  CsphLattice  lattice;
} CsphScene;

/* Counts the particles of body b inside the slab (the lattice is deterministic, so every rank
   generates the same points and keeps its share). */
PETSC_EXTERN PetscErrorCode CsphBodyLattice(const CsphBody *b, CsphLattice lat, PetscInt *n, PetscReal **xy);
PETSC_EXTERN PetscBool      CsphBodiesOverlap(const CsphBody *a, const CsphBody *b);
PETSC_EXTERN PetscBool      CsphBodyContains(const CsphBody *b, PetscReal x, PetscReal y);

#ifdef __cplusplus
}
#endif
#endif
