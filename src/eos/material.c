/* The EOS registry, the materials of a scene and their pair table. */
#include <csph/material.h>
#include <csph/options.h>
#include <string.h>

PetscFunctionList CsphEOSList = NULL;

PetscErrorCode CsphEOSRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphEOSList) PetscFunctionReturn(0);
  PetscCall(CsphRegister(&CsphEOSList, "ideal", CsphEOSCreate_Ideal));
  PetscCall(CsphRegister(&CsphEOSList, "stiffened", CsphEOSCreate_Stiffened));
  PetscCall(CsphRegister(&CsphEOSList, "tait", CsphEOSCreate_Tait));
  PetscCall(CsphRegister(&CsphEOSList, "miegruneisen", CsphEOSCreate_MieGruneisen));
  PetscCall(CsphRegister(&CsphEOSList, "jwl", CsphEOSCreate_JWL));
  PetscCall(CsphRegister(&CsphEOSList, "p_alpha", CsphEOSCreate_PAlpha));
  PetscFunctionReturn(0);
}

PetscReal CsphEOSEnergyBarotropic(const CsphMaterial *m, PetscReal rho, PetscReal P)
{
  (void)m;
  (void)rho;
  (void)P;
  return 0.0;
}

PetscErrorCode CsphEOSDestroyData(CsphMaterial *m)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(m->data));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphEOSCreateWith(CsphMaterial *m, size_t datasize, const CsphEOSOps *ops)
{
  return CsphCreateWith(&m->data, datasize, &m->ops, ops, sizeof(*ops));
}

PetscErrorCode CsphMaterialOptionReal(PetscOptionItems *PetscOptionsObject, const CsphMaterial *m, const char *key,
                                      const char *help, PetscReal def, PetscReal *v, CsphRange range)
{
  char opt[128];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_%s", m->name, key));
  PetscCall(CsphOptionsReal(opt, help, def, v, range, NULL));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphMaterialBurnOptions(PetscOptionItems *PetscOptionsObject, CsphMaterial *m, PetscReal rho0,
                                       PetscReal D, PetscReal Pcj)
{
  char      opt[128];
  PetscInt  n = CSPH_DIM;
  PetscBool set;
  CsphBurn *b = &m->burn;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_burn_point", m->name));
  PetscCall(CsphOptionsRealArray(opt, "Detonation point x,y (r,z) of a programmed burn (none: products at once)",
                                 b->point, 0, &n, CSPH_ANY, &set));
  b->mode = set ? CSPH_BURN_PROGRAMMED : CSPH_BURN_INSTANT;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_burn_plane", m->name));
  PetscCall(CsphOptionsInt(opt, "Burn from the plane through the point normal to this axis (-1: from the point)", -1,
                           &b->plane, -1, CSPH_DIM - 1, NULL));
  PetscCall(
    CsphMaterialReal(m, "burn_speed", "Detonation speed D of the programmed burn", D, &b->speed, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "burn_pcj", "CJ pressure (the compression that burns: V_CJ = 1 - P_CJ/(rho0 D^2))", Pcj,
                             &Pcj, CSPH_POSITIVE));
  b->vcj = 1.0 - Pcj / (rho0 * b->speed * b->speed);
  CsphRequire(PetscOptionsObject->comm, b->vcj > 0,
              "-csph_material_%s_burn_pcj: P_CJ = %g is not below rho0 D^2 = %g (the CJ volume would be %g)", m->name,
              (double)Pcj, (double)(rho0 * b->speed * b->speed), (double)b->vcj);
  /* two smoothing lengths: about the width SPH gives a shock, so the burn does not outrun it */
  PetscCall(
    CsphMaterialReal(m, "burn_width", "Width of the burn front in smoothing lengths", 2.0, &b->width, CSPH_POSITIVE));
  PetscFunctionReturn(0);
}

void CsphMaterialEval(const CsphMaterial *m, PetscReal rho, PetscReal e, PetscReal *P, PetscReal *c)
{
  PetscInt zero = 0;
  m->ops.eval(m, 1, &zero, &rho, &e, &rho, P, c);
}

PetscErrorCode CsphMaterialsSetFromOptions(MPI_Comm comm, PetscReal shock_s, CsphMaterials *ms)
{
  char     *names[CSPH_MAX_MATERIALS + 1];
  PetscInt  nm = CSPH_MAX_MATERIALS + 1;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(CsphEOSRegisterAll());
  PetscCall(CsphStrengthRegisterAll());
  PetscOptionsBegin(comm, NULL, "csph materials", "csph");
  PetscCall(PetscOptionsStringArray("-csph_materials", "Comma-separated material names", "", names, &nm, &set));
  for (PetscInt i = CSPH_MAX_MATERIALS; i < nm; i++) PetscCall(PetscFree(names[i]));
  CsphRequire(comm, nm <= CSPH_MAX_MATERIALS, "-csph_materials: at most %d materials, got %d or more",
              CSPH_MAX_MATERIALS, (int)nm);
  CsphRequire(comm, set && nm > 0, "-csph_materials: no materials declared (for example -csph_materials air)");
  if (!set || nm == 0) { /* -help without a case: list the options of one gas */
    PetscCall(PetscStrallocpy("gas", &names[0]));
    nm = 1;
  }
  ms->nmat = nm;
  for (PetscInt i = 0; i < nm; i++) {
    CsphMaterial *m = &ms->mat[i];
    char          opt[128];
    PetscErrorCode (*create)(CsphMaterial *) = NULL;

    if (strlen(names[i]) >= sizeof(m->name))
      CsphInputError(comm, "-csph_materials: name '%s' longer than %d characters", names[i], (int)sizeof(m->name) - 1);
    PetscCall(PetscStrncpy(m->name, names[i], sizeof(m->name)));
    PetscCall(PetscFree(names[i]));
    PetscCall(PetscMemzero(&m->burn, sizeof(m->burn))); /* inert unless its EOS says otherwise */
    for (PetscInt j = 0; j < i; j++)
      if (!strcmp(ms->mat[j].name, m->name))
        CsphInputError(comm, "-csph_materials: material '%s' declared twice", m->name);
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_eos", m->name));
    PetscCall(CsphOptionsRegistry(opt, "Equation of state", CsphEOSList, "ideal", m->eos, sizeof(m->eos), &create));
    PetscCall((*create)(m));
    PetscCall(m->ops.setfromoptions(PetscOptionsObject, m));
    {
      CsphStrength *st                          = &ms->strength[i];
      PetscErrorCode (*screate)(CsphStrength *) = NULL;
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_strength", m->name));
      PetscCall(CsphOptionsRegistry(opt, "Strength model (none: a fluid)", CsphStrengthList, "none", st->name,
                                    sizeof(st->name), &screate));
      PetscCall((*screate)(st));
      PetscCall(st->ops.setfromoptions(PetscOptionsObject, st, m->name));
    }
    ms->pmin[i]    = m->ops.pmin(m);
    ms->shock_s[i] = shock_s > 0 ? shock_s : m->ops.shock_slope(m);
  }
  PetscOptionsEnd();
  for (PetscInt a = 0; a < nm; a++)
    for (PetscInt b = 0; b < nm; b++) {
      CsphMaterialPair *p = &ms->pair[a * CSPH_MAX_MATERIALS + b];
      p->reconstruct      = (PetscBool)(a == b);
      /* across two materials 0: bodies that met by impact separate under tension (issue 13) */
      p->pfloor = a == b ? ms->pmin[a] : PetscMax(0.0, PetscMax(ms->pmin[a], ms->pmin[b]));
    }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphMaterialsDestroy(CsphMaterials *ms)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < ms->nmat; i++) {
    if (ms->mat[i].ops.destroy) PetscCall(ms->mat[i].ops.destroy(&ms->mat[i]));
    if (ms->strength[i].ops.destroy) PetscCall(ms->strength[i].ops.destroy(&ms->strength[i]));
  }
  ms->nmat = 0;
  PetscFunctionReturn(0);
}

void CsphMaterialsStateNeeds(const CsphMaterials *ms, CsphStateNeeds *needs)
{
  needs->stress     = 0;
  needs->plastic    = PETSC_FALSE;
  needs->compaction = PETSC_FALSE;
  needs->stretch    = PETSC_FALSE;
  for (PetscInt i = 0; i < ms->nmat; i++) {
    needs->stress     = PetscMax(needs->stress, ms->strength[i].ops.nstress);
    needs->plastic    = (PetscBool)(needs->plastic || ms->strength[i].ops.plastic);
    needs->compaction = (PetscBool)(needs->compaction || ms->mat[i].ops.compaction);
  }
}

PetscErrorCode CsphMaterialsFind(MPI_Comm comm, const CsphMaterials *ms, const char *opt, const char *name, PetscInt *k)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < ms->nmat; i++)
    if (!strcmp(ms->mat[i].name, name)) {
      *k = i;
      PetscFunctionReturn(0);
    }
  *k = 0;
  CsphRequire(comm, PETSC_FALSE, "%s: unknown material '%s' (declare it in -csph_materials)", opt, name);
  PetscFunctionReturn(0);
}
