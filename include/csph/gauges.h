/* Pressure gauges: fixed points (-csph_gauges x,y,x,y,...) where the pressure is read after every
   accepted step (-csph_gauge_reading: the pressure of the particle nearest to the point, or the Shepard
   sum over the particles p(x) = sum_b A_b P_b W_b / sum_b A_b W_b, A_b the particle's cross-section in
   r-z, its volume in planar and 3-D, W_b with the particle's own h), written to
   <output>/gauges.csv, and summarised per gauge in run.json from the readings: the peak overpressure
   over the gauge's reading at the start of the run (or -csph_gauge_p0), its time, the positive phase
   (the stretch of positive overpressure that holds the peak, its ends where the readings cross zero),
   the positive impulse (the integral of the overpressure over it, trapezoidal over the steps) and the
   arrival (the overpressure first at half its peak within that phase, the middle of a smeared front).
   Taken from the whole record, not as the readings come in: the lattice's own pressure noise ahead of a
   weak blast (a few 1e-3 of the ambient on a graded lattice) then neither starts nor ends the phase. */
#ifndef CSPH_GAUGES_H
#define CSPH_GAUGES_H
#include <csph/kernel.h>
#include <csph/particles.h>
#include <stdio.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_MAX_GAUGES 64

/* How a gauge reads the pressure at its point: the Shepard sum, or the pressure of the particle nearest to it
   (the value of the particle's own volume, as a finite-volume gauge reads its cell; no kernel smoothing on top of
   the scheme's own front) */
typedef enum { CSPH_GAUGE_SHEPARD, CSPH_GAUGE_NEAREST } CsphGaugeReading;
PETSC_EXTERN const char *CsphGaugeReadingNames[];

typedef struct {
  PetscInt         n;
  CsphGaugeReading reading; /* -csph_gauge_reading */
  PetscReal        x[CSPH_MAX_GAUGES][CSPH_DIM];
  PetscReal        p0_opt; /* -csph_gauge_p0 (< 0: each gauge's first reading) */
  PetscReal        p0[CSPH_MAX_GAUGES];
  PetscInt         nrec, cap; /* readings so far */
  PetscReal       *t, *op;    /* their times and overpressures (n per reading) */
  PetscBool        started;
  FILE            *csv; /* rank 0 */
} CsphGauges;

PETSC_EXTERN PetscErrorCode CsphGaugesSetFromOptions(PetscOptionItems *, MPI_Comm comm, CsphGauges *g);
/* Opens <outdir>/gauges.csv (rank 0; a restarted run starts it again from the restart time) */
PETSC_EXTERN PetscErrorCode CsphGaugesPrepare(CsphGauges *g, MPI_Comm comm, const char *outdir);
/* One reading at time t from the n owned records (positions, h, V, r and P derived) */
PETSC_EXTERN PetscErrorCode CsphGaugesRecord(CsphGauges *g, MPI_Comm comm, const CsphKernel *k, PetscInt n,
                                             const CsphPart *rec, PetscReal t);
/* Peak overpressure and its time, the positive phase that holds it: arrival (half the peak), impulse and
   end (the zero crossing after it); -1 for times not reached (no positive reading; a phase still open) */
typedef struct {
  PetscReal peak, tpeak, arrival, impulse, end;
} CsphGaugeSummary;
PETSC_EXTERN CsphGaugeSummary CsphGaugesSummarise(const CsphGauges *g, PetscInt i);
/* The "gauges" member of run.json (rank 0), with its leading comma */
PETSC_EXTERN void           CsphGaugesJSON(const CsphGauges *g, FILE *f);
PETSC_EXTERN PetscErrorCode CsphGaugesDestroy(CsphGauges *g);

#ifdef __cplusplus
}
#endif
#endif
