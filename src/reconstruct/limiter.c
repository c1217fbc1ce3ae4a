#include <csph/reconstruct.h>
#include <string.h>

const char *CsphReconstructionNames[] = {"none", "muscl", NULL};
const char *CsphCorrectionNames[]     = {"none", "kgc", NULL};
const char *CsphLimiterNames[]        = {"minmod", "vanleer", "mc", NULL};

static PetscReal Minmod(PetscReal d, PetscReal D) { return CsphMinmod(d, D); }
static PetscReal VanLeer(PetscReal d, PetscReal D) { return CsphVanLeer(d, D); }
static PetscReal MC(PetscReal d, PetscReal D) { return CsphMC(d, D); }
static const CsphLimiter registry[] = {{"minmod", Minmod}, {"vanleer", VanLeer}, {"mc", MC}};

PetscErrorCode CsphLimiterFromName(const char *name, CsphLimiter *l)
{
  PetscFunctionBegin;
  for (size_t i = 0; i < sizeof(registry) / sizeof(registry[0]); i++)
    if (!strcmp(name, registry[i].name)) { *l = registry[i]; PetscFunctionReturn(0); }
  SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "-csph_limiter: unknown limiter '%s' (choices: minmod, vanleer, mc)", name);
}

void CsphSymInverseClamped(const PetscReal L[3], PetscReal emin, PetscReal Li[3])
{
  PetscReal a = L[0], b = L[1], c = L[2];
  PetscReal m = 0.5 * (a + c), r = PetscSqrtReal(0.25 * (a - c) * (a - c) + b * b);
  PetscReal l1 = m + r, l2 = m - r; /* l1 >= l2 */
  if (l2 < emin) {
    if (l1 < emin) { a = c = emin; b = 0; }
    else {
      /* raise the small eigenvalue along its eigenvector v: L + (emin - l2) v v^T */
      PetscReal vx = b, vy = l2 - a, wx = l2 - c, wy = b;
      if (vx * vx + vy * vy < wx * wx + wy * wy) { vx = wx; vy = wy; }
      PetscReal nn = vx * vx + vy * vy, dl = emin - l2;
      if (nn > 0) { a += dl * vx * vx / nn; b += dl * vx * vy / nn; c += dl * vy * vy / nn; }
      else { a = PetscMax(a, emin); c = PetscMax(c, emin); }
    }
  }
  PetscReal det = a * c - b * b;
  Li[0] = c / det; Li[1] = -b / det; Li[2] = a / det;
}
