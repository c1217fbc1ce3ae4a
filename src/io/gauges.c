/* Pressure gauges (include/csph/gauges.h). */
#include <csph/gauges.h>
#include <csph/options.h>

const char *CsphGaugeReadingNames[] = {"shepard", "nearest", NULL};

PetscErrorCode CsphGaugesSetFromOptions(PetscOptionItems *PetscOptionsObject, MPI_Comm comm, CsphGauges *g)
{
  PetscReal v[CSPH_MAX_GAUGES * CSPH_DIM] = {0}; /* (-help shows the first entry) */
  PetscInt  nv                            = CSPH_MAX_GAUGES * CSPH_DIM;
  PetscBool set;
  PetscInt  reading = CSPH_GAUGE_NEAREST;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(g, sizeof(*g)));
  PetscCall(CsphOptionsChoice("-csph_gauge_reading", "How a gauge reads the pressure at its point",
                              CsphGaugeReadingNames, &reading, NULL));
  g->reading = (CsphGaugeReading)reading;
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
  g->nrec    = 0;
  if (rank) PetscFunctionReturn(0);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/gauges.csv", outdir));
  g->csv = fopen(path, "w");
  PetscCheck(g->csv, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s", path);
  fprintf(g->csv, "# csph pressure gauges (Pa), %s at these points:",
          g->reading == CSPH_GAUGE_NEAREST ? "the nearest particle's" : "Shepard-interpolated");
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

static inline PetscReal Dist2(const PetscReal a[CSPH_DIM], const PetscReal b[CSPH_DIM])
{
  PetscReal d[CSPH_DIM];
  for (int c = 0; c < CSPH_DIM; c++) d[c] = a[c] - b[c];
  return CsphDot(d, d);
}

/* -csph_gauge_reading nearest: this rank's sum of the pressures of the particles nearest to gauge i in s[2i] and
   their count in s[2i + 1] (several at exactly the same distance, as on a lattice symmetric about the gauge's ray:
   the caller's sums over ranks give their mean). The smallest distance is reduced over ranks first, so the reading
   does not depend on the rank count. */
static PetscErrorCode Nearest(const CsphGauges *g, MPI_Comm comm, PetscInt n, const CsphPart *rec, PetscReal *s)
{
  PetscReal d2[CSPH_MAX_GAUGES];

  PetscFunctionBegin;
  for (PetscInt i = 0; i < g->n; i++) d2[i] = PETSC_MAX_REAL;
  for (PetscInt b = 0; b < n; b++)
    for (PetscInt i = 0; i < g->n; i++) d2[i] = PetscMin(d2[i], Dist2(g->x[i], rec[b].x));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, d2, g->n, MPIU_REAL, MPIU_MIN, comm));
  for (PetscInt b = 0; b < n; b++)
    for (PetscInt i = 0; i < g->n; i++)
      if (Dist2(g->x[i], rec[b].x) == d2[i]) s[2 * i] += rec[b].P, s[2 * i + 1] += 1.0;
  PetscFunctionReturn(0);
}

/* -csph_gauge_reading shepard: this rank's sums of A P W and A W in s[2i], s[2i + 1] (each particle with its own h) */
static void Shepard(const CsphGauges *g, const CsphKernel *k, PetscInt n, const CsphPart *rec, PetscReal *s)
{
  for (PetscInt b = 0; b < n; b++) {
    const CsphPart *p = &rec[b];
    const PetscReal A = p->V / p->r, reach = k->support * p->h;
    for (PetscInt i = 0; i < g->n; i++) {
      const PetscReal q2 = Dist2(g->x[i], p->x);
      if (q2 >= reach * reach) continue;
      const PetscReal w = A * CsphKernelW(k, PetscSqrtReal(q2) / p->h, p->h);
      s[2 * i] += w * p->P;
      s[2 * i + 1] += w;
    }
  }
}

PetscErrorCode CsphGaugesRecord(CsphGauges *g, MPI_Comm comm, const CsphKernel *k, PetscInt n, const CsphPart *rec,
                                PetscReal t)
{
  PetscReal s[2 * CSPH_MAX_GAUGES];

  PetscFunctionBegin;
  if (!g->n) PetscFunctionReturn(0);
  PetscCall(PetscArrayzero(s, 2 * g->n));
  if (g->reading == CSPH_GAUGE_NEAREST) PetscCall(Nearest(g, comm, n, rec, s));
  else Shepard(g, k, n, rec, s);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, s, 2 * g->n, MPIU_REAL, MPIU_SUM, comm));
  if (g->csv) fprintf(g->csv, "%.9e", (double)t);
  if (g->nrec == g->cap) {
    PetscReal *tt, *oo;
    g->cap = 2 * g->cap + 256;
    PetscCall(PetscMalloc2(g->cap, &tt, g->cap * g->n, &oo));
    PetscCall(PetscArraycpy(tt, g->t, g->nrec));
    PetscCall(PetscArraycpy(oo, g->op, g->nrec * g->n));
    PetscCall(PetscFree2(g->t, g->op));
    g->t  = tt;
    g->op = oo;
  }
  g->t[g->nrec] = t;
  for (PetscInt i = 0; i < g->n; i++) {
    const PetscReal p = s[2 * i + 1] > 0 ? s[2 * i] / s[2 * i + 1] : 0.0;
    if (g->csv) fprintf(g->csv, ",%.9e", (double)p);
    if (!g->started) g->p0[i] = g->p0_opt >= 0 ? g->p0_opt : p;
    g->op[g->nrec * g->n + i] = p - g->p0[i];
  }
  g->nrec++;
  if (g->csv) fprintf(g->csv, "\n");
  g->started = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* Where the readings of gauge i cross zero between records k - 1 and k (linear) */
static PetscReal Crossing(const CsphGauges *g, PetscInt i, PetscInt k)
{
  const PetscReal a = g->op[(k - 1) * g->n + i], b = g->op[k * g->n + i];
  return g->t[k - 1] + (g->t[k] - g->t[k - 1]) * a / (a - b);
}

CsphGaugeSummary CsphGaugesSummarise(const CsphGauges *g, PetscInt i)
{
  CsphGaugeSummary s  = {0, -1, -1, 0, -1};
  PetscInt         kp = 0, k0, k1;
  if (!g->nrec) return s;
  for (PetscInt k = 0; k < g->nrec; k++)
    if (g->op[k * g->n + i] > g->op[kp * g->n + i]) kp = k;
  s.peak  = g->op[kp * g->n + i];
  s.tpeak = g->t[kp];
  if (!(s.peak > 0)) return s;
  for (k0 = kp; k0 > 0 && g->op[(k0 - 1) * g->n + i] > 0; k0--) {}
  for (k1 = kp; k1 + 1 < g->nrec && g->op[(k1 + 1) * g->n + i] > 0; k1++) {}
  const PetscReal t0 = k0 > 0 ? Crossing(g, i, k0) : g->t[0];
  s.end              = k1 + 1 < g->nrec ? Crossing(g, i, k1 + 1) : -1;
  /* trapezoids over the records inside, and the two partial intervals out to the crossings */
  if (k0 > 0) s.impulse += 0.5 * g->op[k0 * g->n + i] * (g->t[k0] - t0);
  for (PetscInt k = k0 + 1; k <= k1; k++)
    s.impulse += 0.5 * (g->op[(k - 1) * g->n + i] + g->op[k * g->n + i]) * (g->t[k] - g->t[k - 1]);
  if (s.end >= 0) s.impulse += 0.5 * g->op[k1 * g->n + i] * (s.end - g->t[k1]);
  for (PetscInt k = k0; k <= kp; k++)
    if (g->op[k * g->n + i] >= 0.5 * s.peak) {
      s.arrival = k > k0 ? g->t[k - 1] + (g->t[k] - g->t[k - 1]) * (0.5 * s.peak - g->op[(k - 1) * g->n + i]) /
                                           (g->op[k * g->n + i] - g->op[(k - 1) * g->n + i])
                         : g->t[k];
      break;
    }
  return s;
}

void CsphGaugesJSON(const CsphGauges *g, FILE *f)
{
  if (!g->n) return;
  fprintf(f, ",\n  \"gauge_reading\": \"%s\"", CsphGaugeReadingNames[g->reading]);
  fprintf(f, ",\n  \"gauges\": [");
  for (PetscInt i = 0; i < g->n; i++) {
    const CsphGaugeSummary s = CsphGaugesSummarise(g, i);
    fprintf(f, "%s\n    {\"x\": [", i ? "," : "");
    for (int d = 0; d < CSPH_DIM; d++) fprintf(f, "%s%.9g", d ? ", " : "", (double)g->x[i][d]);
    fprintf(f,
            "], \"p_ambient\": %.9g, \"peak_overpressure\": %.9g, \"t_peak\": %.9g, \"arrival\": %.9g, "
            "\"positive_impulse\": %.9g, \"positive_phase_end\": %.9g}",
            (double)g->p0[i], (double)s.peak, (double)s.tpeak, (double)s.arrival, (double)s.impulse, (double)s.end);
  }
  fprintf(f, "\n  ]");
}

PetscErrorCode CsphGaugesDestroy(CsphGauges *g)
{
  PetscFunctionBegin;
  if (g->csv) fclose(g->csv);
  g->csv = NULL;
  PetscCall(PetscFree2(g->t, g->op));
  g->nrec = g->cap = 0;
  PetscFunctionReturn(0);
}
