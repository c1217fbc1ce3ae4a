#include <csph/eos.h>
#include <string.h>

/* Ideal gas: P = (gamma - 1) rho e, c^2 = gamma P / rho. */
static void IdealEval(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e, PetscReal *P, PetscReal *c)
{
  const PetscReal g = m->gamma, gm1 = g - 1.0;
  for (PetscInt k = 0; k < n; k++) {
    PetscInt  i = idx[k];
    PetscReal p = gm1 * rho[i] * e[i];
    P[i]        = p;
    c[i]        = PetscSqrtReal(PetscMax(g * p / rho[i], 0.0));
  }
}
static PetscReal IdealEnergy(const CsphMaterial *m, PetscReal rho, PetscReal P) { return P / ((m->gamma - 1.0) * rho); }

static const CsphEOS registry[] = {{"ideal", IdealEval, IdealEnergy}};
const char *CsphEOSNames[] = {"ideal", NULL};

PetscErrorCode CsphEOSFromName(const char *name, const CsphEOS **eos)
{
  PetscFunctionBegin;
  for (size_t i = 0; i < sizeof(registry) / sizeof(registry[0]); i++)
    if (!strcmp(name, registry[i].name)) { *eos = &registry[i]; PetscFunctionReturn(0); }
  *eos = NULL;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphMaterialSetFromOptions(PetscOptionItems *PetscOptionsObject, CsphMaterial *m, const char *name)
{
  char      opt[128], eosname[CSPH_NAME_LEN] = "ideal";
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(m->name, name, sizeof(m->name)));
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_eos", name));
  PetscCall(PetscOptionsString(opt, "Equation of state (ideal)", "", eosname, eosname, sizeof(eosname), &set));
  PetscCall(CsphEOSFromName(eosname, &m->eos));
  if (!m->eos) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "%s: unknown equation of state '%s' (choices: ideal)", opt, eosname);
  m->gamma = 1.4;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_gamma", name));
  PetscCall(PetscOptionsReal(opt, "Adiabatic exponent", "", m->gamma, &m->gamma, NULL));
  if (!(m->gamma > 1.0)) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "%s: gamma must be > 1, got %g", opt, (double)m->gamma);
  PetscFunctionReturn(0);
}

void CsphMaterialEval(const CsphMaterial *m, PetscReal rho, PetscReal e, PetscReal *P, PetscReal *c)
{
  PetscInt zero = 0;
  m->eos->eval(m, 1, &zero, &rho, &e, P, c);
}
