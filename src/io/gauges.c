/* Pressure gauges (include/csph/gauges.h). */
#include <csph/gauges.h>
#include <csph/options.h>

PetscErrorCode CsphGaugesSetFromOptions(PetscOptionItems *PetscOptionsObject, MPI_Comm comm, CsphGauges *g)
{
  PetscReal v[CSPH_MAX_GAUGES * CSPH_DIM];
  PetscInt  nv = CSPH_MAX_GAUGES * CSPH_DIM;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(g, sizeof(*g)));
  PetscCall(CsphOptionsRealArray("-csph_gauges",
                                 CSPH_DIM == 2 ? "Pressure gauges x,y (r,z) of each, into gauges.csv"
                                               : "Pressure gauges x,y,z of each, into gauges.csv",
                                 v, 1, &nv, CSPH_ANY, &set));
  CsphRequire(comm, !set || nv % CSPH_DIM == 0, "-csph_gauges: %" PetscInt_FMT " numbers, expected %d per gauge", nv,
              CSPH_DIM);
  g->n = set ? nv / CSPH_DIM : 0;
  for (PetscInt i = 0; i < g->n; i++)
    for (int d = 0; d < CSPH_DIM; d++) g->x[i][d] = v[i * CSPH_DIM + d];
  PetscCall(CsphOptionsReal("-csph_gauge_p0",
                            "Ambient pressure of the gauges' overpressure (-1: each gauge's first reading)", -1.0,
                            &g->p0_opt, CSPH_ANY, NULL));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphGaugesPrepare(CsphGauges *g, MPI_Comm comm, const char *outdir)
{
  char           path[PETSC_MAX_PATH_LEN + 32];
  PetscMPIInt    rank;
  const PetscInt n = g->n;

  PetscFunctionBegin;
  if (!n) PetscFunctionReturn(0);
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  g->started = PETSC_FALSE;
  if (rank) PetscFunctionReturn(0);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/gauges.csv", outdir));
  g->csv = fopen(path, "w");
  PetscCheck(g->csv, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s", path);
  fprintf(g->csv, "# csph pressure gauges (Pa), Shepard-interpolated at these points:");
  for (PetscInt i = 0; i < n; i++) {
    fprintf(g->csv, " g%" PetscInt_FMT " = (", i);
    for (int d = 0; d < CSPH_DIM; d++) fprintf(g->csv, "%s%.9g", d ? ", " : "", (double)g->x[i][d]);
    fprintf(g->csv, ")");
  }
  fprintf(g->csv, "\nt");
  for (PetscInt i = 0; i < n; i++) fprintf(g->csv, ",g%" PetscInt_FMT, i);
  fprintf(g->csv, "\n");
  PetscFunctionReturn(0);
}

PetscErrorCode CsphGaugesRecord(CsphGauges *g, MPI_Comm comm, const CsphKernel *k, PetscInt n, const CsphPart *rec,
                                PetscReal t)
{
  PetscReal s[2 * CSPH_MAX_GAUGES];

  PetscFunctionBegin;
  if (!g->n) PetscFunctionReturn(0);
  PetscCall(PetscArrayzero(s, 2 * g->n));
  for (PetscInt b = 0; b < n; b++) {
    const CsphPart *p = &rec[b];
    const PetscReal A = p->V / p->r, reach = k->support * p->h;
    for (PetscInt i = 0; i < g->n; i++) {
      PetscReal d[CSPH_DIM];
      for (int c = 0; c < CSPH_DIM; c++) d[c] = g->x[i][c] - p->x[c];
      const PetscReal q2 = CsphDot(d, d);
      if (q2 >= reach * reach) continue;
      const PetscReal w = A * CsphKernelW(k, PetscSqrtReal(q2) / p->h, p->h);
      s[2 * i] += w * p->P;
      s[2 * i + 1] += w;
    }
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, s, 2 * g->n, MPIU_REAL, MPIU_SUM, comm));
  if (g->csv) fprintf(g->csv, "%.9e", (double)t);
  for (PetscInt i = 0; i < g->n; i++) {
    const PetscReal p = s[2 * i + 1] > 0 ? s[2 * i] / s[2 * i + 1] : 0.0;
    if (g->csv) fprintf(g->csv, ",%.9e", (double)p);
    if (!g->started) {
      g->p0[i]      = g->p0_opt >= 0 ? g->p0_opt : p;
      g->peak[i]    = p - g->p0[i];
      g->tpeak[i]   = t;
      g->arrival[i] = g->tpos_end[i] = -1;
      g->impulse[i]                  = 0;
      g->phase[i]                    = 0;
    } else {
      const PetscReal op = p - g->p0[i], opl = g->plast[i] - g->p0[i];
      if (op > g->peak[i]) {
        g->peak[i]  = op;
        g->tpeak[i] = t;
      }
      if (g->phase[i] == 0 && op > 1e-3 * PetscAbsReal(g->p0[i])) {
        g->phase[i]   = 1;
        g->arrival[i] = t;
      } else if (g->phase[i] == 1) {
        if (op < 0) {
          g->phase[i]    = 2;
          g->tpos_end[i] = t;
          g->impulse[i] += 0.5 * opl * (t - g->tlast) * opl / (opl - op); /* up to the zero crossing */
        } else g->impulse[i] += 0.5 * (op + opl) * (t - g->tlast);
      }
    }
    g->plast[i] = p;
  }
  if (g->csv) fprintf(g->csv, "\n");
  g->tlast   = t;
  g->started = PETSC_TRUE;
  PetscFunctionReturn(0);
}

void CsphGaugesJSON(const CsphGauges *g, FILE *f)
{
  if (!g->n) return;
  fprintf(f, ",\n  \"gauges\": [");
  for (PetscInt i = 0; i < g->n; i++) {
    fprintf(f, "%s\n    {\"x\": [", i ? "," : "");
    for (int d = 0; d < CSPH_DIM; d++) fprintf(f, "%s%.9g", d ? ", " : "", (double)g->x[i][d]);
    fprintf(f,
            "], \"p_ambient\": %.9g, \"peak_overpressure\": %.9g, \"t_peak\": %.9g, \"arrival\": %.9g, "
            "\"positive_impulse\": %.9g, \"positive_phase_end\": %.9g}",
            (double)g->p0[i], (double)g->peak[i], (double)g->tpeak[i], (double)g->arrival[i], (double)g->impulse[i],
            (double)g->tpos_end[i]);
  }
  fprintf(f, "\n  ]");
}

PetscErrorCode CsphGaugesDestroy(CsphGauges *g)
{
  PetscFunctionBegin;
  if (g->csv) fclose(g->csv);
  g->csv = NULL;
  PetscFunctionReturn(0);
}
