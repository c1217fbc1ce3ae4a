#include <csph/sim.h>
#include <string.h>

/* A choice among names, as PetscOptionsEList, but an unknown value is a one-line user error
   that names the option, the value and the choices. Call between PetscOptionsBegin/End. */
PetscErrorCode CsphOptionsChoice(PetscOptionItems *PetscOptionsObject, MPI_Comm comm, const char *opt, const char *help, const char *const *names, PetscInt *value, PetscBool *set)
{
  char      buf[64], list[256] = "", text[512];
  PetscInt  n = 0;
  PetscBool flg;

  PetscFunctionBegin;
  while (names[n]) {
    if (n) PetscCall(PetscStrlcat(list, ", ", sizeof(list)));
    PetscCall(PetscStrlcat(list, names[n], sizeof(list)));
    n++;
  }
  PetscCall(PetscSNPrintf(text, sizeof(text), "%s (%s)", help, list));
  PetscCall(PetscStrncpy(buf, names[*value], sizeof(buf)));
  PetscCall(PetscOptionsString(opt, text, "", buf, buf, sizeof(buf), &flg));
  if (set) *set = flg;
  for (PetscInt i = 0; i < n; i++)
    if (!strcmp(buf, names[i])) { *value = i; PetscFunctionReturn(0); }
  CsphInputError(comm, "%s: unknown value '%s' (choices: %s)", opt, buf, list);
}
