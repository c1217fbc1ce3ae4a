#include <csph/eos.h>
#include <string.h>

/* Stiffened gas (ideal gas: p_inf = 0): P = (gamma - 1) rho e - gamma p_inf,
   c^2 = gamma (P + p_inf) / rho. A state with c^2 < 0 (for the ideal gas: e < 0) is not
   admissible: c is returned as -1 so the caller can stop the run cleanly. */
static void StiffenedEval(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e, PetscReal *P, PetscReal *c)
{
  const PetscReal g = m->gamma, gm1 = g - 1.0, pinf = m->pinf;
  for (PetscInt k = 0; k < n; k++) {
    PetscInt  i  = idx[k];
    PetscReal p  = gm1 * rho[i] * e[i] - g * pinf;
    PetscReal c2 = g * (p + pinf) / rho[i];
    P[i]         = p;
    c[i]         = c2 >= 0 ? PetscSqrtReal(c2) : -1.0;
  }
}
static PetscReal StiffenedEnergy(const CsphMaterial *m, PetscReal rho, PetscReal P) { return (P + m->gamma * m->pinf) / ((m->gamma - 1.0) * rho); }

static const CsphEOS registry[] = {{"ideal", StiffenedEval, StiffenedEnergy}, {"stiffened", StiffenedEval, StiffenedEnergy}};
const char *CsphEOSNames[] = {"ideal", "stiffened", NULL};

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
  PetscCall(PetscOptionsString(opt, "Equation of state (ideal, stiffened)", "", eosname, eosname, sizeof(eosname), &set));
  PetscCall(CsphEOSFromName(eosname, &m->eos));
  if (!m->eos) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "%s: unknown equation of state '%s' (choices: ideal, stiffened)", opt, eosname);
  m->gamma = 1.4;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_gamma", name));
  PetscCall(PetscOptionsReal(opt, "Adiabatic exponent", "", m->gamma, &m->gamma, NULL));
  if (!(m->gamma > 1.0)) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "%s: gamma must be > 1, got %g", opt, (double)m->gamma);
  m->pinf = 0;
  if (!strcmp(m->eos->name, "stiffened")) {
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_pinf", name));
    PetscCall(PetscOptionsReal(opt, "Stiffened-gas pressure constant p_inf", "", m->pinf, &m->pinf, NULL));
    if (!(m->pinf >= 0)) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "%s: p_inf must be >= 0, got %g", opt, (double)m->pinf);
  }
  PetscFunctionReturn(0);
}

void CsphMaterialEval(const CsphMaterial *m, PetscReal rho, PetscReal e, PetscReal *P, PetscReal *c)
{
  PetscInt zero = 0;
  m->eos->eval(m, 1, &zero, &rho, &e, P, c);
}
