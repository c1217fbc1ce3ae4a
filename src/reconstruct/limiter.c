/* Limiters (registry), the guarded symmetric inverse and the mirror of gradient records. */
#include <csph/reconstruct.h>
#include <csph/fields.h>
#include <csph/options.h>

const char *CsphReconstructionNames[] = {"none", "muscl", NULL};
const char *CsphCorrectionNames[]     = {"none", "kgc", NULL};

static PetscReal Minmod(PetscReal d, PetscReal D)
{
  return CsphMinmod(d, D);
}
static PetscReal VanLeer(PetscReal d, PetscReal D)
{
  return CsphVanLeer(d, D);
}
static PetscReal MC(PetscReal d, PetscReal D)
{
  return CsphMC(d, D);
}

#define LIMITER(fname, str, fn, k) \
  static PetscErrorCode fname(void *obj) \
  { \
    CsphLimiter *l = (CsphLimiter *)obj; \
    l->name        = str; \
    l->f           = fn; \
    l->kind        = k; \
    return 0; \
  }
LIMITER(CreateMinmod, "minmod", Minmod, CSPH_LIMITER_MINMOD)
LIMITER(CreateVanLeer, "vanleer", VanLeer, CSPH_LIMITER_VANLEER)
LIMITER(CreateMC, "mc", MC, CSPH_LIMITER_MC)

PetscFunctionList CsphLimiterList = NULL;

PetscErrorCode CsphLimiterRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphLimiterList) PetscFunctionReturn(0);
  PetscCall(CsphRegister(&CsphLimiterList, "minmod", CreateMinmod));
  PetscCall(CsphRegister(&CsphLimiterList, "vanleer", CreateVanLeer));
  PetscCall(CsphRegister(&CsphLimiterList, "mc", CreateMC));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphLimiterFromName(MPI_Comm comm, const char *name, CsphLimiter *l)
{
  PetscFunctionBegin;
  PetscCall(CsphLimiterRegisterAll());
  PetscCall(CsphRegistryCreate(comm, CsphLimiterList, "-csph_limiter", name, l));
  PetscFunctionReturn(0);
}

void CsphGradReflect(CsphGrad *g, PetscInt k, PetscBool noslip)
{
  CsphParityReflect(CSPH_PARITY_SYMTENSOR, k, g->Li);
  CsphParityReflect(CSPH_PARITY_VECTOR, k, g->g[CSPH_Q_RHO]);
  CsphParityReflect(CSPH_PARITY_VECTOR, k, g->g[CSPH_Q_P]);
  if (!noslip) CsphParityReflect(CSPH_PARITY_TENSOR, k, &g->g[CSPH_Q_U][0]);
  else
    for (int i = 0; i < CSPH_DIM; i++)
      for (int j = 0; j < CSPH_DIM; j++)
        if (j != k) g->g[CSPH_Q_U + i][j] = -g->g[CSPH_Q_U + i][j];
}

void CsphStressGradReflect(CsphStressGrad *g, PetscInt k, PetscBool noslip)
{
  for (int c = 0; c < CSPH_NSYM; c++) {
    const PetscReal sc = !noslip && ((CsphSymRow(c) == k) != (CsphSymCol(c) == k)) ? -1.0 : 1.0;
    for (int j = 0; j < CSPH_DIM; j++) g->g[c][j] *= j == k ? -sc : sc;
  }
}

#if CSPH_DIM == 2
void CsphSymInverseClamped(const PetscReal L[3], PetscReal emin, PetscReal Li[3])
{
  PetscReal a = L[0], b = L[1], c = L[2];
  PetscReal m = 0.5 * (a + c), r = PetscSqrtReal(0.25 * (a - c) * (a - c) + b * b);
  PetscReal l1 = m + r, l2 = m - r; /* l1 >= l2 */
  if (l2 < emin) {
    if (l1 < emin) {
      a = c = emin;
      b     = 0;
    } else {
      /* raise the small eigenvalue along its eigenvector v: L + (emin - l2) v v^T */
      PetscReal vx = b, vy = l2 - a, wx = l2 - c, wy = b;
      if (vx * vx + vy * vy < wx * wx + wy * wy) {
        vx = wx;
        vy = wy;
      }
      PetscReal nn = vx * vx + vy * vy, dl = emin - l2;
      if (nn > 0) {
        a += dl * vx * vx / nn;
        b += dl * vx * vy / nn;
        c += dl * vy * vy / nn;
      } else {
        a = PetscMax(a, emin);
        c = PetscMax(c, emin);
      }
    }
  }
  PetscReal det = a * c - b * b;
  Li[0]         = c / det;
  Li[1]         = -b / det;
  Li[2]         = a / det;
}
#else
/* 3-D: cyclic Jacobi eigen-decomposition, eigenvalues raised to emin, V diag(1/l) V^T */
void CsphSymInverseClamped(const PetscReal L[6], PetscReal emin, PetscReal Li[6])
{
  PetscReal A[3][3] = {{L[0], L[1], L[2]}, {L[1], L[3], L[4]}, {L[2], L[4], L[5]}},
            V[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 50; sweep++) {
    PetscReal off = PetscAbsReal(A[0][1]) + PetscAbsReal(A[0][2]) + PetscAbsReal(A[1][2]);
    if (off <= 1e-15 * (PetscAbsReal(A[0][0]) + PetscAbsReal(A[1][1]) + PetscAbsReal(A[2][2])) || off == 0) break;
    for (int p = 0; p < 2; p++)
      for (int q = p + 1; q < 3; q++) {
        if (A[p][q] == 0) continue;
        const PetscReal th = 0.5 * (A[q][q] - A[p][p]) / A[p][q];
        const PetscReal t  = (th >= 0 ? 1.0 : -1.0) / (PetscAbsReal(th) + PetscSqrtReal(th * th + 1.0));
        const PetscReal c = 1.0 / PetscSqrtReal(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; k++) { /* A <- A G, V <- V G */
          const PetscReal akp = A[k][p], akq = A[k][q], vkp = V[k][p], vkq = V[k][q];
          A[k][p] = c * akp - s * akq;
          A[k][q] = s * akp + c * akq;
          V[k][p] = c * vkp - s * vkq;
          V[k][q] = s * vkp + c * vkq;
        }
        for (int k = 0; k < 3; k++) { /* A <- G^T A */
          const PetscReal apk = A[p][k], aqk = A[q][k];
          A[p][k] = c * apk - s * aqk;
          A[q][k] = s * apk + c * aqk;
        }
      }
  }
  PetscReal il[3];
  for (int k = 0; k < 3; k++) il[k] = 1.0 / PetscMax(A[k][k], emin);
  for (int c = 0; c < 6; c++) {
    const int i = CsphSymRow(c), j = CsphSymCol(c);
    Li[c] = V[i][0] * il[0] * V[j][0] + V[i][1] * il[1] * V[j][1] + V[i][2] * il[2] * V[j][2];
  }
}
#endif
