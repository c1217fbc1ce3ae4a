/* The one validation layer for options. Every csph option is read through these helpers,
   between PetscOptionsBegin/End, so that -help lists it with its default and a bad value is a
   one-line input error naming the option and the value (include/csph/error.h):
   - numbers: present with a value (a bare flag is an error, not the default), the whole string
     a number (no "1e-3xyz"), finite, inside the given range, arrays of exactly the expected
     length;
   - names (case and material names): letters, digits and _ . + -, not starting with '.';
   - paths: a non-empty value;
   - choices: among a list of names or a PetscFunctionList registry.
   Range checks are skipped under -help, so every option is listed even without a case; syntax
   checks are not. */
#ifndef CSPH_OPTIONS_H
#define CSPH_OPTIONS_H
#include <petscsys.h>
#include <csph/error.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  PetscReal lo, hi;
  PetscBool lo_open, hi_open; /* open ends exclude the bound */
} CsphRange;

#define CSPH_ANY                             ((CsphRange){-PETSC_MAX_REAL, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE})
#define CSPH_POSITIVE                        ((CsphRange){0.0, PETSC_MAX_REAL, PETSC_TRUE, PETSC_FALSE})
#define CSPH_NONNEGATIVE                     ((CsphRange){0.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE})
#define CSPH_RANGE(lo, hi, lo_open, hi_open) ((CsphRange){(lo), (hi), (lo_open), (hi_open)})

PETSC_EXTERN PetscErrorCode CsphOptionsReal_Private(PetscOptionItems *, const char *opt, const char *help,
                                                    PetscReal def, PetscReal *v, CsphRange r, PetscBool *set);
PETSC_EXTERN PetscErrorCode CsphOptionsInt_Private(PetscOptionItems *, const char *opt, const char *help, PetscInt def,
                                                   PetscInt *v, PetscInt lo, PetscInt hi, PetscBool *set);
/* exactly *n numbers on entry (nmax on entry when nmin < *n: between nmin and *n); count on return */
PETSC_EXTERN PetscErrorCode CsphOptionsRealArray_Private(PetscOptionItems *, const char *opt, const char *help,
                                                         PetscReal *v, PetscInt nmin, PetscInt *n, CsphRange r,
                                                         PetscBool *set);
PETSC_EXTERN PetscErrorCode CsphOptionsIntArray_Private(PetscOptionItems *, const char *opt, const char *help,
                                                        PetscInt *v, PetscInt *n, PetscInt lo, PetscInt hi,
                                                        PetscBool *set);
PETSC_EXTERN PetscErrorCode CsphOptionsName_Private(PetscOptionItems *, const char *opt, const char *help,
                                                    const char *def, char *v, size_t len, PetscBool *set);
PETSC_EXTERN PetscErrorCode CsphOptionsPath_Private(PetscOptionItems *, const char *opt, const char *help,
                                                    const char *def, char *v, size_t len, PetscBool *set);
PETSC_EXTERN PetscErrorCode CsphOptionsChoice_Private(PetscOptionItems *, const char *opt, const char *help,
                                                      const char *const *names, PetscInt *value, PetscBool *set);
/* A registered type: lists the registry's names in -help; returns the creator of the chosen one. */
PETSC_EXTERN PetscErrorCode CsphOptionsRegistry_Private(PetscOptionItems *, const char *opt, const char *help,
                                                        PetscFunctionList list, const char *def, char *name, size_t len,
                                                        void (**fn)(void));
/* Adds a type to a registry (a PetscFunctionList freed at PetscFinalize). */
PETSC_EXTERN PetscErrorCode CsphRegistryAdd(PetscFunctionList *list, const char *name, void (*fn)(void));
#define CsphRegister(list, name, fn) CsphRegistryAdd(list, name, (void (*)(void))(fn))
/* For the create function of a registered type with an ops table and private data (EOS, strength
   model): zeroed data of datasize bytes in *data, and *ops = *from (opsbytes long) */
PETSC_EXTERN PetscErrorCode CsphCreateWith(void **data, size_t datasize, void *ops, const void *from, size_t opsbytes);
/* A creator fills the object it is given (a CsphKernel, CsphRiemann, ...) */
typedef PetscErrorCode (*CsphCreateFn)(void *obj);
/* Finds `name` in `list` (a one-line error naming opt and the choices otherwise) and calls its
   creator on obj. */
PETSC_EXTERN PetscErrorCode CsphRegistryCreate(MPI_Comm comm, PetscFunctionList list, const char *opt, const char *name,
                                               void *obj);
/* Creator of `name` in `list`, or a one-line error naming `opt` and the choices. */
PETSC_EXTERN PetscErrorCode CsphRegistryFind(MPI_Comm comm, PetscFunctionList list, const char *opt, const char *name,
                                             void (**fn)(void));
/* Before PetscInitialize: every -options_file on the command line exists and each of its lines
   is a PETSc option line ("-key [value]", "alias -a -b", comments, blank). Returns 0, or 1 with a
   one-line message naming the file, the line and what is wrong (PETSc itself would stop inside
   PetscInitialize with a traceback). No MPI or PETSc calls. geom receives the -csph_geometry that
   PETSc will see (command line and files in order, the last wins), unchanged when none is given. */
PETSC_EXTERN int CsphOptionsFilesCheck(int argc, char **argv, char *msg, size_t len, char *geom, size_t glen);

#define CsphOptionsReal(o, h, d, v, r, s)     CsphOptionsReal_Private(PetscOptionsObject, o, h, d, v, r, s)
#define CsphOptionsInt(o, h, d, v, lo, hi, s) CsphOptionsInt_Private(PetscOptionsObject, o, h, d, v, lo, hi, s)
#define CsphOptionsRealArray(o, h, v, nmin, n, r, s) \
  CsphOptionsRealArray_Private(PetscOptionsObject, o, h, v, nmin, n, r, s)
#define CsphOptionsIntArray(o, h, v, n, lo, hi, s) \
  CsphOptionsIntArray_Private(PetscOptionsObject, o, h, v, n, lo, hi, s)
#define CsphOptionsName(o, h, d, v, l, s)    CsphOptionsName_Private(PetscOptionsObject, o, h, d, v, l, s)
#define CsphOptionsPath(o, h, d, v, l, s)    CsphOptionsPath_Private(PetscOptionsObject, o, h, d, v, l, s)
#define CsphOptionsChoice(o, h, names, v, s) CsphOptionsChoice_Private(PetscOptionsObject, o, h, names, v, s)
#define CsphOptionsRegistry(o, h, list, d, name, len, fn) \
  CsphOptionsRegistry_Private(PetscOptionsObject, o, h, list, d, name, len, (void (**)(void))(fn))

/* A cross-option check (not a single value's range): skipped under -help like range checks. */
#define CsphRequire(comm, cond, ...) \
  do { \
    PetscBool help_; \
    PetscCall(PetscOptionsHasHelp(NULL, &help_)); \
    if (!(cond) && !help_) CsphInputError(comm, __VA_ARGS__); \
  } while (0)

#ifdef __cplusplus
}
#endif
#endif
