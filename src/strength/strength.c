/* Registry of strength models (include/csph/strength.h). */
#include <csph/strength.h>
#include <csph/options.h>
#include <csph/derive.h>
#include <csph/stress.h>

PetscFunctionList CsphStrengthList = NULL;

PetscErrorCode CsphStrengthRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphStrengthList) PetscFunctionReturn(0);
  PetscCall(CsphRegister(&CsphStrengthList, "none", CsphStrengthCreate_None));
  PetscCall(CsphRegister(&CsphStrengthList, "elastic", CsphStrengthCreate_Elastic));
  PetscCall(CsphRegister(&CsphStrengthList, "elastic_plastic", CsphStrengthCreate_ElasticPlastic));
  PetscCall(CsphRegister(&CsphStrengthList, "johnson_cook", CsphStrengthCreate_JohnsonCook));
  PetscCall(CsphRegister(&CsphStrengthList, "drucker_prager", CsphStrengthCreate_DruckerPrager));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphStrengthCreateWith(CsphStrength *s, size_t datasize, const CsphStrengthOps *ops)
{
  return CsphCreateWith(&s->data, datasize, &s->ops, ops, sizeof(*ops));
}

PetscErrorCode CsphStrengthRequired(PetscOptionItems *PetscOptionsObject, const char *material, const char *key,
                                    const char *help, PetscReal *v)
{
  char      opt[128];
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_%s", material, key));
  PetscCall(CsphOptionsReal(opt, help, *v, v, CSPH_POSITIVE, &set));
  CsphRequire(PetscOptionsObject->comm, set, "%s: a solid needs its %s", opt, help);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphStrengthDestroyData(CsphStrength *s)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(s->data));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphMaterialsAfterStep(const CsphMaterials *mats, const CsphStateLayout *L, PetscInt n, PetscReal *st,
                                      const PetscInt *mat, const CsphView *v, PetscReal dt)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < n && L->crush >= 0; i++) {
    PetscReal *x = &st[i * L->bs];
    x[L->crush]  = PetscMax(x[L->crush], -x[L->eps]);
  }
  if (L->nstress <= 0) PetscFunctionReturn(0);
  for (PetscInt i = 0; i < n; i++) {
    const CsphStrength *s = &mats->strength[mat[i]];
    PetscReal          *x = &st[i * L->bs];
    if (!s->ops.moduli) continue;
    /* the EOS's own bulk modulus: the view's c is the longitudinal one, c_l^2 = c^2 + 4G/(3 rho) */
    CsphStrengthState q = CsphViewStrengthState(v, L, x, i, v->rho[i] * v->c[i] * v->c[i] - 4.0 * v->G[i] / 3.0);
    PetscReal         G, Y;
    s->ops.moduli(s, &q, &G, &Y);
    /* a rate-dependent yield: the rate of the plastic strain this step's return would make at the
       static yield, then the yield at that rate (one fixed-point step; rate-independent models
       return the same Y) */
    const PetscReal seq = CsphVonMises(&x[L->stress]);
    if (seq > Y && dt > 0) {
      q.rate = (seq - Y) / (3.0 * G * dt);
      s->ops.moduli(s, &q, &G, &Y);
    }
    const PetscReal dp = CsphRadialReturn(G, Y, &x[L->stress]);
    if (L->plastic >= 0) x[L->plastic] += dp;
  }
  PetscFunctionReturn(0);
}
