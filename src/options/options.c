/* The validation layer of include/csph/options.h. Each helper first looks at the raw string
   (PetscOptionsFindPair), so a bare flag, a non-number or a non-finite value is a one-line
   input error, then registers the option with PETSc's own PetscOptions* call for -help. */
#define _POSIX_C_SOURCE 200809L /* strtok_r */
#include <csph/options.h>
#include <ctype.h>
#include <strings.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

static PetscBool Help(void)
{
  PetscBool h = PETSC_FALSE;
  PetscOptionsHasHelp(NULL, &h);
  return h;
}

/* The raw value of opt: *given if the option is present; a present option needs a value. */
static PetscErrorCode Raw(MPI_Comm comm, const char *opt, const char **value, PetscBool *given)
{
  PetscFunctionBegin;
  PetscCall(PetscOptionsFindPair(NULL, NULL, opt, value, given));
  if (*given && (!*value || !(*value)[0])) CsphInputError(comm, "%s: needs a value", opt);
  PetscFunctionReturn(0);
}

/* One number, the whole token, finite. */
static PetscErrorCode ParseReal(MPI_Comm comm, const char *opt, const char *tok, size_t len, PetscReal *v)
{
  char   buf[128], *end;
  double d;

  PetscFunctionBegin;
  if (len == 0 || len >= sizeof(buf))
    CsphInputError(comm, "%s: expected a number, got '%.*s'", opt, (int)PetscMin(len, 64), tok);
  memcpy(buf, tok, len);
  buf[len] = 0;
  errno    = 0;
  d        = strtod(buf, &end);
  if (end == buf || *end) CsphInputError(comm, "%s: expected a number, got '%s'", opt, buf);
  if (!isfinite(d) || errno == ERANGE) CsphInputError(comm, "%s: must be a finite number, got '%s'", opt, buf);
  *v = (PetscReal)d;
  PetscFunctionReturn(0);
}

static PetscErrorCode ParseInt(MPI_Comm comm, const char *opt, const char *tok, size_t len, PetscInt *v)
{
  char      buf[64], *end;
  long long k;

  PetscFunctionBegin;
  if (len == 0 || len >= sizeof(buf))
    CsphInputError(comm, "%s: expected an integer, got '%.*s'", opt, (int)PetscMin(len, 32), tok);
  memcpy(buf, tok, len);
  buf[len] = 0;
  errno    = 0;
  k        = strtoll(buf, &end, 10);
  if (end == buf || *end) CsphInputError(comm, "%s: expected an integer, got '%s'", opt, buf);
  if (errno == ERANGE || k > PETSC_MAX_INT || k < PETSC_MIN_INT)
    CsphInputError(comm, "%s: integer out of range, got '%s'", opt, buf);
  *v = (PetscInt)k;
  PetscFunctionReturn(0);
}

static PetscBool InRange(PetscReal v, CsphRange r)
{
  if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return PETSC_FALSE;
  if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return PETSC_FALSE;
  return PETSC_TRUE;
}

static void Describe(CsphRange r, char *buf, size_t len)
{
  const PetscBool lo = r.lo > -PETSC_MAX_REAL, hi = r.hi < PETSC_MAX_REAL;
  if (lo && hi)
    snprintf(buf, len, "%g %s value %s %g", (double)r.lo, r.lo_open ? "<" : "<=", r.hi_open ? "<" : "<=", (double)r.hi);
  else if (lo) snprintf(buf, len, "%s %g", r.lo_open ? ">" : ">=", (double)r.lo);
  else if (hi) snprintf(buf, len, "%s %g", r.hi_open ? "<" : "<=", (double)r.hi);
  else snprintf(buf, len, "finite");
}

static PetscErrorCode CheckRange(MPI_Comm comm, const char *opt, PetscReal v, CsphRange r)
{
  char what[96];

  PetscFunctionBegin;
  if (Help() || InRange(v, r)) PetscFunctionReturn(0);
  Describe(r, what, sizeof(what));
  CsphInputError(comm, "%s: must be %s, got %g", opt, what, (double)v);
}

PetscErrorCode CsphOptionsReal_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                       PetscReal def, PetscReal *v, CsphRange r, PetscBool *set)
{
  const char *raw;
  PetscBool   given;
  PetscReal   x = def;

  PetscFunctionBegin;
  PetscCall(Raw(PetscOptionsObject->comm, opt, &raw, &given));
  if (given) PetscCall(ParseReal(PetscOptionsObject->comm, opt, raw, strlen(raw), &x));
  PetscCall(PetscOptionsReal(opt, help, "", def, v, NULL));
  *v = given ? x : def;
  if (given) PetscCall(CheckRange(PetscOptionsObject->comm, opt, *v, r));
  if (set) *set = given;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOptionsInt_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                      PetscInt def, PetscInt *v, PetscInt lo, PetscInt hi, PetscBool *set)
{
  const char *raw;
  PetscBool   given;
  PetscInt    k = def;

  PetscFunctionBegin;
  PetscCall(Raw(PetscOptionsObject->comm, opt, &raw, &given));
  if (given) PetscCall(ParseInt(PetscOptionsObject->comm, opt, raw, strlen(raw), &k));
  PetscCall(PetscOptionsInt(opt, help, "", def, v, NULL));
  *v = given ? k : def;
  if (given && !Help() && (k < lo || k > hi)) {
    if (hi == PETSC_MAX_INT)
      CsphInputError(PetscOptionsObject->comm, "%s: must be >= %" PetscInt_FMT ", got %" PetscInt_FMT, opt, lo, k);
    CsphInputError(PetscOptionsObject->comm, "%s: must be %" PetscInt_FMT " to %" PetscInt_FMT ", got %" PetscInt_FMT,
                   opt, lo, hi, k);
  }
  if (set) *set = given;
  PetscFunctionReturn(0);
}

/* Splits a comma-separated list into at most nmax tokens; the count may exceed nmax (reported). */
static PetscInt Tokens(const char *s, PetscInt nmax, const char **tok, size_t *len)
{
  PetscInt n = 0;
  for (const char *p = s;; p++) {
    const char *q = p;
    while (*q && *q != ',') q++;
    if (n < nmax) {
      tok[n] = p;
      len[n] = (size_t)(q - p);
    }
    n++;
    if (!*q) break;
    p = q;
  }
  return n;
}

static PetscErrorCode CheckCount(MPI_Comm comm, const char *opt, PetscInt got, PetscInt nmin, PetscInt nmax)
{
  PetscFunctionBegin;
  if (got >= nmin && got <= nmax) PetscFunctionReturn(0);
  if (nmin == nmax)
    CsphInputError(comm, "%s: expected %" PetscInt_FMT " comma-separated values, got %" PetscInt_FMT, opt, nmin, got);
  CsphInputError(comm, "%s: expected %" PetscInt_FMT " to %" PetscInt_FMT " comma-separated values, got %" PetscInt_FMT,
                 opt, nmin, nmax, got);
}

#define CSPH_MAX_ARRAY 192

PetscErrorCode CsphOptionsRealArray_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                            PetscReal *v, PetscInt nmin, PetscInt *n, CsphRange r, PetscBool *set)
{
  const char *raw, *tok[CSPH_MAX_ARRAY];
  size_t      len[CSPH_MAX_ARRAY];
  PetscBool   given;
  PetscInt    nmax = *n, got = 0, nn = *n;
  PetscReal   x[CSPH_MAX_ARRAY];

  PetscFunctionBegin;
  if (nmin <= 0 || nmin > nmax) nmin = nmax;
  PetscCheck(nmax <= CSPH_MAX_ARRAY, PETSC_COMM_SELF, PETSC_ERR_PLIB, "%s: array too long", opt);
  PetscCall(Raw(PetscOptionsObject->comm, opt, &raw, &given));
  if (given) {
    got = Tokens(raw, nmax, tok, len);
    PetscCall(CheckCount(PetscOptionsObject->comm, opt, got, nmin, nmax));
    for (PetscInt k = 0; k < got; k++) PetscCall(ParseReal(PetscOptionsObject->comm, opt, tok[k], len[k], &x[k]));
  }
  PetscCall(PetscOptionsRealArray(opt, help, "", v, &nn, NULL));
  if (given) {
    for (PetscInt k = 0; k < got; k++) {
      v[k] = x[k];
      PetscCall(CheckRange(PetscOptionsObject->comm, opt, v[k], r));
    }
    *n = got;
  } else *n = 0;
  if (set) *set = given;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOptionsIntArray_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                           PetscInt *v, PetscInt *n, PetscInt lo, PetscInt hi, PetscBool *set)
{
  const char *raw, *tok[CSPH_MAX_ARRAY];
  size_t      len[CSPH_MAX_ARRAY];
  PetscBool   given;
  PetscInt    nmax = *n, got = 0, nn = *n, x[CSPH_MAX_ARRAY];

  PetscFunctionBegin;
  PetscCheck(nmax <= CSPH_MAX_ARRAY, PETSC_COMM_SELF, PETSC_ERR_PLIB, "%s: array too long", opt);
  PetscCall(Raw(PetscOptionsObject->comm, opt, &raw, &given));
  if (given) {
    got = Tokens(raw, nmax, tok, len);
    PetscCall(CheckCount(PetscOptionsObject->comm, opt, got, 1, nmax));
    for (PetscInt k = 0; k < got; k++) {
      PetscCall(ParseInt(PetscOptionsObject->comm, opt, tok[k], len[k], &x[k]));
      if (!Help() && (x[k] < lo || x[k] > hi))
        CsphInputError(PetscOptionsObject->comm,
                       "%s: values must be %" PetscInt_FMT " to %" PetscInt_FMT ", got %" PetscInt_FMT, opt, lo, hi,
                       x[k]);
    }
  }
  PetscCall(PetscOptionsIntArray(opt, help, "", v, &nn, NULL));
  if (given)
    for (PetscInt k = 0; k < got; k++) v[k] = x[k];
  *n = got;
  if (set) *set = given;
  PetscFunctionReturn(0);
}

/* Names become file names and option prefixes: no path separators, no leading dot. */
static PetscBool ValidName(const char *s)
{
  if (!s[0] || s[0] == '.' || s[0] == '-') return PETSC_FALSE;
  for (const char *p = s; *p; p++)
    if (!(isalnum((unsigned char)*p) || *p == '_' || *p == '.' || *p == '+' || *p == '-')) return PETSC_FALSE;
  return PETSC_TRUE;
}

/* A string option with a value; a name must also pass ValidName. */
static PetscErrorCode Text(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help, const char *def,
                           char *v, size_t len, PetscBool *set, PetscBool name)
{
  const char *raw;
  PetscBool   given;

  PetscFunctionBegin;
  PetscCall(Raw(PetscOptionsObject->comm, opt, &raw, &given));
  if (given && strlen(raw) >= len)
    CsphInputError(PetscOptionsObject->comm, "%s: longer than %d characters", opt, (int)len - 1);
  if (v != def) PetscCall(PetscStrncpy(v, def, len));
  PetscCall(PetscOptionsString(opt, help, "", def, v, len, NULL));
  if (given && name && !ValidName(v))
    CsphInputError(PetscOptionsObject->comm,
                   "%s: '%s' is not a valid name (letters, digits, _ . + -, not starting with . or -)", opt, v);
  if (set) *set = given;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOptionsName_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                       const char *def, char *v, size_t len, PetscBool *set)
{
  return Text(PetscOptionsObject, opt, help, def, v, len, set, PETSC_TRUE);
}

PetscErrorCode CsphOptionsPath_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                       const char *def, char *v, size_t len, PetscBool *set)
{
  return Text(PetscOptionsObject, opt, help, def, v, len, set, PETSC_FALSE);
}

PetscErrorCode CsphOptionsChoice_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                         const char *const *names, PetscInt *value, PetscBool *set)
{
  char        buf[64], list[256] = "", text[512];
  const char *raw;
  PetscInt    n = 0;
  PetscBool   given;

  PetscFunctionBegin;
  PetscCall(Raw(PetscOptionsObject->comm, opt, &raw, &given));
  while (names[n]) {
    if (n) PetscCall(PetscStrlcat(list, ", ", sizeof(list)));
    PetscCall(PetscStrlcat(list, names[n], sizeof(list)));
    n++;
  }
  PetscCall(PetscSNPrintf(text, sizeof(text), "%s (%s)", help, list));
  PetscCall(PetscStrncpy(buf, names[*value], sizeof(buf)));
  PetscCall(PetscOptionsString(opt, text, "", buf, buf, sizeof(buf), NULL));
  if (set) *set = given;
  for (PetscInt i = 0; i < n; i++)
    if (!strcmp(buf, names[i])) {
      *value = i;
      PetscFunctionReturn(0);
    }
  CsphInputError(PetscOptionsObject->comm, "%s: unknown value '%s' (choices: %s)", opt, buf, list);
}

PetscErrorCode CsphRegistryFind(MPI_Comm comm, PetscFunctionList list, const char *opt, const char *name,
                                void (**fn)(void))
{
  const char **names;
  int          n;
  char         choices[512] = "";

  PetscFunctionBegin;
  PetscCall(PetscFunctionListFind(list, name, fn));
  if (*fn) PetscFunctionReturn(0);
  PetscCall(PetscFunctionListGet(list, &names, &n));
  for (int i = 0; i < n && names[i]; i++) {
    if (i) PetscCall(PetscStrlcat(choices, ", ", sizeof(choices)));
    PetscCall(PetscStrlcat(choices, names[i], sizeof(choices)));
  }
  PetscCall(PetscFree(names));
  CsphInputError(comm, "%s: unknown value '%s' (choices: %s)", opt, name, choices);
}

PetscErrorCode CsphRegistryCreate(MPI_Comm comm, PetscFunctionList list, const char *opt, const char *name, void *obj)
{
  CsphCreateFn create = NULL;

  PetscFunctionBegin;
  PetscCall(CsphRegistryFind(comm, list, opt, name, (void (**)(void)) & create));
  PetscCall((*create)(obj));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOptionsRegistry_Private(PetscOptionItems *PetscOptionsObject, const char *opt, const char *help,
                                           PetscFunctionList list, const char *def, char *name, size_t len,
                                           void (**fn)(void))
{
  const char *raw;
  PetscBool   given;

  PetscFunctionBegin;
  PetscCall(Raw(PetscOptionsObject->comm, opt, &raw, &given));
  PetscCall(PetscOptionsFList(opt, help, "", list, def, name, len, NULL));
  if (!given) PetscCall(PetscStrncpy(name, def, len));
  PetscCall(CsphRegistryFind(PetscOptionsObject->comm, list, opt, name, fn));
  PetscFunctionReturn(0);
}

/* Registries are freed together at PetscFinalize. */
#define CSPH_MAX_REGISTRIES 16
static PetscFunctionList *registries[CSPH_MAX_REGISTRIES];
static int                nregistries = 0;

static PetscErrorCode RegistriesDestroy(void)
{
  PetscFunctionBegin;
  for (int i = 0; i < nregistries; i++) PetscCall(PetscFunctionListDestroy(registries[i]));
  nregistries = 0;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphRegistryAdd(PetscFunctionList *list, const char *name, void (*fn)(void))
{
  PetscFunctionBegin;
  if (!*list) {
    PetscCheck(nregistries < CSPH_MAX_REGISTRIES, PETSC_COMM_SELF, PETSC_ERR_PLIB, "too many registries");
    if (!nregistries) PetscCall(PetscRegisterFinalize(RegistriesDestroy));
    registries[nregistries++] = list;
  }
  PetscCall(PetscFunctionListAdd(list, name, fn));
  PetscFunctionReturn(0);
}

/* A PETSc option key: '-' and a letter (a negative number is a value) */
static int IsKey(const char *t)
{
  return t[0] == '-' && isalpha((unsigned char)t[1]);
}

/* geom: the value of the file's last -csph_geometry line, left as it is when there is none */
static int CheckFile(const char *file, char *msg, size_t len, char *geom, size_t glen)
{
  FILE *f = fopen(file, "r");
  char  line[4096];
  int   no = 0;

  if (!f) {
    snprintf(msg, len, "-options_file: cannot read '%s' (%s)", file, strerror(errno));
    return 1;
  }
  while (fgets(line, sizeof(line), f)) {
    char *tok[4] = {NULL, NULL, NULL, NULL}, *save = NULL, *c = strchr(line, '#');
    int   n = 0;
    no++;
    if (c) *c = 0;
    for (char *t = strtok_r(line, " \t\r\n", &save); t; t = strtok_r(NULL, " \t\r\n", &save)) {
      if (n < 4) tok[n] = t;
      n++;
    }
    if (!n) continue;
    if (!strcasecmp(tok[0], "alias") ? (n != 3 || !IsKey(tok[1]) || !IsKey(tok[2]))
                                     : (!IsKey(tok[0]) || n > 2 || (n == 2 && IsKey(tok[1])))) {
      snprintf(msg, len, "-options_file: '%s' line %d is not an option line ('-name value', one per line): %.60s%s",
               file, no, tok[0], n > 1 ? " ..." : "");
      fclose(f);
      return 1;
    }
    if (n == 2 && !strcmp(tok[0], "-csph_geometry")) snprintf(geom, glen, "%s", tok[1]);
  }
  fclose(f);
  return 0;
}

int CsphOptionsFilesCheck(int argc, char **argv, char *msg, size_t len, char *geom, size_t glen)
{
  for (int i = 1; i < argc; i++) {
    /* PETSc reads the command line in order, an options file where it is named: the last wins */
    if (!strcmp(argv[i], "-csph_geometry") && i + 1 < argc && !IsKey(argv[i + 1]))
      snprintf(geom, glen, "%s", argv[++i]);
    if (strcmp(argv[i], "-options_file")) continue;
    if (i + 1 >= argc || IsKey(argv[i + 1])) {
      snprintf(msg, len, "-options_file: needs a file name");
      return 1;
    }
    if (CheckFile(argv[++i], msg, len, geom, glen)) return 1;
  }
  return 0;
}

PetscErrorCode CsphCreateWith(void **data, size_t datasize, void *ops, const void *from, size_t opsbytes)
{
  PetscFunctionBegin;
  PetscCall(PetscCalloc(datasize, data));
  PetscCall(PetscMemcpy(ops, from, opsbytes));
  PetscFunctionReturn(0);
}
