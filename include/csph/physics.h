/* The physics of a run, chosen per scene from the options through the registries: geometry,
   scheme (pair factor), contact solver, kernel, reconstruction and correction, materials. This
   is all the RHS reads besides the particles. */
#ifndef CSPH_PHYSICS_H
#define CSPH_PHYSICS_H
#include <csph/geometry.h>
#include <csph/kernel.h>
#include <csph/riemann.h>
#include <csph/reconstruct.h>
#include <csph/material.h>
#include <csph/derive.h>
#ifdef __cplusplus
extern "C" {
#endif

/* The contact velocity in the strain equation (eqs. 12, 15; docs/method-notes.md 7c): the talk's
   U* - U_a, or split into the mean of the two contact states (the exact divergence of linear
   fields) and the Riemann part U* - mean, exchanged between the pair so that it is neutral in the
   particles' reference volumes (it then no longer leaves a net expansion behind a shock). */
typedef enum { CSPH_STRAIN_CONTACT = 0, CSPH_STRAIN_SPLIT = 1 } CsphStrainForm;
PETSC_EXTERN const char *CsphStrainNames[];

/* The energy terms of pairs touching the near-axis zone: blend (the talk's switch to the
   parshikov2000 scheme, which does not conserve energy) or exchange (the scheme's own symmetric
   pair factor, no energy source: total energy conserved; docs/method-notes.md 4). */
typedef enum { CSPH_AXIS_ENERGY_BLEND = 0, CSPH_AXIS_ENERGY_EXCHANGE = 1 } CsphAxisEnergy;
PETSC_EXTERN const char *CsphAxisEnergyNames[];
/* What a particle at the h cap weighs with in the kernel sums: its own volume m/(g rho) (own), or
   the volume its capped h holds, its rates scaled to match (held; docs/method-notes.md 17) */
typedef enum { CSPH_CAP_OWN = 0, CSPH_CAP_HELD = 1 } CsphCapWeight;
PETSC_EXTERN const char *CsphCapWeightNames[];
/* -csph_contact_impedance: rho c of the reconstructed states or of the two particles */
typedef enum { CSPH_CONTACT_Z_RECONSTRUCTED, CSPH_CONTACT_Z_OWN } CsphContactZ;
PETSC_EXTERN const char *CsphContactZNames[];
/* -csph_h_aniso_form: the elliptic kernel's W' along the pair line, or its true gradient with a full L */
typedef enum { CSPH_ANISO_PAIRLINE, CSPH_ANISO_GRADIENT } CsphAnisoForm;
PETSC_EXTERN const char *CsphAnisoFormNames[];

typedef struct {
  const CsphGeometry *geom;
  CsphScheme          scheme; /* as configured */
  const CsphScheme   *pair;   /* used by the pair loop (the geometry's choice) */
  CsphRiemann         riemann;
  CsphKernel          kernel;
  CsphLimiter         limiter;
  PetscInt            reconstruction, correction; /* CSPH_RECON_*, CSPH_CORR_* */
  PetscReal           eta, h_max, axis_zone, axis_blend, kgc_eig_min, shock_s;
  CsphEnergyForm      energy;
  CsphStrainForm      strain;
  PetscReal           gas_shear;    /* -csph_gas_shear: shear impedance of a fluid pair, a fraction of its Z */
  PetscReal           volume_relax; /* -csph_volume_relax: eps relaxes toward the tiling volume over this many h/c */
  PetscInt            contact_z;    /* -csph_contact_impedance (CsphContactZ) */
  PetscReal           h_stretch;    /* -csph_h_stretch: largest factor on h for a stretched fluid lattice (1: off) */
  PetscReal           h_aniso;      /* -csph_h_aniso: largest axis ratio of a fluid's elliptic kernel (1: off) */
  PetscInt            aniso_form;   /* -csph_h_aniso_form (CsphAnisoForm) */
  CsphAxisEnergy      axis_energy;
  PetscReal           axis_background; /* < 0: the lowest pressure of the state, at least 0 */
  PetscReal           dual_eta;
  PetscInt            cap_weight; /* CSPH_CAP_* */
  CsphMaterials       mats;
} CsphPhysics;

PETSC_EXTERN PetscErrorCode CsphPhysicsSetFromOptions(MPI_Comm comm, CsphPhysics *ph);
PETSC_EXTERN PetscErrorCode CsphPhysicsDestroy(CsphPhysics *ph);
/* What the derivation steps need (include/csph/derive.h) */
PETSC_EXTERN void CsphPhysicsDeriveCtx(const CsphPhysics *ph, const CsphStateLayout *L, CsphDeriveCtx *ctx);
/* Gradient pass needed (MUSCL or correction) */
static inline PetscBool CsphPhysicsGradients(const CsphPhysics *ph)
{
  return (PetscBool)(ph->reconstruction != CSPH_RECON_NONE || ph->correction != CSPH_CORR_NONE);
}

#ifdef __cplusplus
}
#endif
#endif
