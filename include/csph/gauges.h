/* Pressure gauges: fixed points (-csph_gauges x,y,x,y,...) where the pressure is interpolated after
   every accepted step (Shepard sum over the particles: p(x) = sum_b A_b P_b W_b / sum_b A_b W_b,
   A_b the particle's cross-section in r-z, its volume in planar and 3-D), written to
   <output>/gauges.csv, and summarised per gauge in run.json: the peak overpressure over the gauge's
   reading at the start of the run (or -csph_gauge_p0), its time, the arrival time (overpressure first
   above 1e-3 of the ambient pressure) and the positive-phase impulse (the integral of the overpressure
   from arrival until it first falls below zero again, trapezoidal over the steps). */
#ifndef CSPH_GAUGES_H
#define CSPH_GAUGES_H
#include <csph/kernel.h>
#include <csph/particles.h>
#include <stdio.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_MAX_GAUGES 64

typedef struct {
  PetscInt  n;
  PetscReal x[CSPH_MAX_GAUGES][CSPH_DIM];
  PetscReal p0_opt; /* -csph_gauge_p0 (< 0: each gauge's first reading) */
  PetscReal p0[CSPH_MAX_GAUGES], peak[CSPH_MAX_GAUGES], tpeak[CSPH_MAX_GAUGES], arrival[CSPH_MAX_GAUGES];
  PetscReal impulse[CSPH_MAX_GAUGES], tpos_end[CSPH_MAX_GAUGES], plast[CSPH_MAX_GAUGES];
  PetscInt  phase[CSPH_MAX_GAUGES]; /* 0 before arrival, 1 in the positive phase, 2 after it */
  PetscReal tlast;
  PetscBool started;
  FILE     *csv; /* rank 0 */
} CsphGauges;

PETSC_EXTERN PetscErrorCode CsphGaugesSetFromOptions(PetscOptionItems *, MPI_Comm comm, CsphGauges *g);
/* Opens <outdir>/gauges.csv (rank 0; a restarted run starts it again from the restart time) */
PETSC_EXTERN PetscErrorCode CsphGaugesPrepare(CsphGauges *g, MPI_Comm comm, const char *outdir);
/* One reading at time t from the n owned records (positions, h, V, r and P derived) */
PETSC_EXTERN PetscErrorCode CsphGaugesRecord(CsphGauges *g, MPI_Comm comm, const CsphKernel *k, PetscInt n,
                                             const CsphPart *rec, PetscReal t);
/* The "gauges" member of run.json (rank 0), with its leading comma */
PETSC_EXTERN void           CsphGaugesJSON(const CsphGauges *g, FILE *f);
PETSC_EXTERN PetscErrorCode CsphGaugesDestroy(CsphGauges *g);

#ifdef __cplusplus
}
#endif
#endif
