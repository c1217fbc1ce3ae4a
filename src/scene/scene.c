/* Scene set-up from the options database: materials, bodies, lattice (cases/NAME.opts). */
#include <csph/sim.h>
#include <string.h>
#include <math.h>

const char *CsphShapeNames[]   = {"rect", "disk", NULL};
const char *CsphLatticeNames[] = {"square", "hex", NULL};

PetscBool CsphBodiesOverlap(const CsphBody *a, const CsphBody *b)
{
  if (a->shape == CSPH_SHAPE_DISK && b->shape == CSPH_SHAPE_RECT) return CsphBodiesOverlap(b, a);
  if (a->shape == CSPH_SHAPE_RECT && b->shape == CSPH_SHAPE_RECT)
    return (PetscMin(a->box[1], b->box[1]) > PetscMax(a->box[0], b->box[0]) && PetscMin(a->box[3], b->box[3]) > PetscMax(a->box[2], b->box[2])) ? PETSC_TRUE : PETSC_FALSE;
  if (a->shape == CSPH_SHAPE_DISK) {
    PetscReal dx = a->centre[0] - b->centre[0], dy = a->centre[1] - b->centre[1];
    return dx * dx + dy * dy < (a->radius + b->radius) * (a->radius + b->radius) ? PETSC_TRUE : PETSC_FALSE;
  }
  /* rect a, disk b: distance from the centre to the rectangle */
  PetscReal cx = PetscMin(PetscMax(b->centre[0], a->box[0]), a->box[1]), cy = PetscMin(PetscMax(b->centre[1], a->box[2]), a->box[3]);
  PetscReal dx = cx - b->centre[0], dy = cy - b->centre[1];
  return dx * dx + dy * dy < b->radius * b->radius ? PETSC_TRUE : PETSC_FALSE;
}

PetscBool CsphBodyContains(const CsphBody *b, PetscReal x, PetscReal y)
{
  if (b->shape == CSPH_SHAPE_RECT) return (x >= b->box[0] && x < b->box[1] && y >= b->box[2] && y < b->box[3]) ? PETSC_TRUE : PETSC_FALSE;
  PetscReal dx = x - b->centre[0], dy = y - b->centre[1];
  return dx * dx + dy * dy < b->radius * b->radius ? PETSC_TRUE : PETSC_FALSE;
}

/* Lattice points of a body and the area each stands for. Rectangles are tiled exactly
   (spacing adjusted to fit a whole number of rows); disks keep the lattice points inside. */
PetscErrorCode CsphBodyLattice(const CsphBody *b, CsphLattice lat, PetscInt *n, PetscReal **xy)
{
  const PetscReal rowf = lat == CSPH_LATTICE_HEX ? 0.5 * PetscSqrtReal(3.0) : 1.0;
  PetscReal       x0, y0, dx, dy;
  PetscInt        nx, ny, k = 0;

  PetscFunctionBegin;
  if (b->shape == CSPH_SHAPE_RECT) {
    PetscReal Lx = b->box[1] - b->box[0], Ly = b->box[3] - b->box[2];
    nx = PetscMax(1, (PetscInt)round(Lx / b->dx));
    ny = PetscMax(1, (PetscInt)round(Ly / (b->dx * rowf)));
    dx = Lx / nx; dy = Ly / ny; x0 = b->box[0]; y0 = b->box[2];
  } else {
    dx = b->dx; dy = b->dx * rowf;
    nx = 2 * (PetscInt)PetscCeilReal(b->radius / dx) + 2;
    ny = 2 * (PetscInt)PetscCeilReal(b->radius / dy) + 2;
    x0 = b->centre[0] - 0.5 * nx * dx; y0 = b->centre[1] - 0.5 * ny * dy;
  }
  PetscCall(PetscMalloc1(3 * nx * ny, xy));
  for (PetscInt j = 0; j < ny; j++) {
    for (PetscInt i = 0; i < nx; i++) {
      PetscReal sh = lat == CSPH_LATTICE_HEX ? (j % 2 ? 0.25 : -0.25) * dx : 0.0;
      PetscReal x = x0 + (i + 0.5) * dx + sh, y = y0 + (j + 0.5) * dy;
      if (b->shape == CSPH_SHAPE_DISK) {
        PetscReal rx = x - b->centre[0], ry = y - b->centre[1];
        if (rx * rx + ry * ry >= b->radius * b->radius) continue;
      }
      (*xy)[3 * k] = x; (*xy)[3 * k + 1] = y; (*xy)[3 * k + 2] = dx * dy;
      k++;
    }
  }
  *n = k;
  PetscFunctionReturn(0);
}

static PetscErrorCode MaterialIndex(CsphSim *sim, const char *opt, const char *name, PetscInt *m)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < sim->scene.nmat; i++)
    if (!strcmp(sim->scene.mat[i].name, name)) { *m = i; PetscFunctionReturn(0); }
  *m = 0;
  CsphRequire(sim, PETSC_FALSE, "%s: unknown material '%s' (declare it in -csph_materials)", opt, name);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSceneSetFromOptions(CsphSim *sim)
{
  CsphScene *sc = &sim->scene;
  char      *names[CSPH_MAX_MATERIALS];
  PetscInt   nm = CSPH_MAX_MATERIALS, lat = CSPH_LATTICE_SQUARE;
  PetscBool  set;
  char       opt[128];

  PetscFunctionBegin;
  PetscOptionsBegin(sim->comm, NULL, "csph scene: materials and bodies", "csph");
  PetscCall(PetscOptionsStringArray("-csph_materials", "Comma-separated material names", "", names, &nm, &set));
  {
    /* the array holds CSPH_MAX_MATERIALS names: a longer list would be cut silently */
    char      buf[4096];
    PetscBool has;
    PetscCall(PetscOptionsGetString(NULL, NULL, "-csph_materials", buf, sizeof(buf), &has));
    PetscInt commas = 0;
    for (char *c = buf; has && *c; c++) commas += *c == ',';
    CsphRequire(sim, !has || commas < CSPH_MAX_MATERIALS, "-csph_materials: at most %d materials, got %d", CSPH_MAX_MATERIALS, (int)commas + 1);
  }
  CsphRequire(sim, set && nm > 0, "-csph_materials: no materials declared (for example -csph_materials air)");
  if (!set || nm == 0) { /* -help without a case: list the options of one gas body */
    PetscCall(PetscStrallocpy("gas", &names[0]));
    nm = 1;
  }
  sc->nmat = nm;
  for (PetscInt i = 0; i < nm; i++) {
    PetscCall(CsphMaterialSetFromOptions(PetscOptionsObject, &sc->mat[i], names[i]));
    PetscCall(PetscFree(names[i]));
  }
  sc->dx = 0.01;
  PetscCall(PetscOptionsReal("-csph_dx", "Particle spacing (default of every body)", "", sc->dx, &sc->dx, NULL));
  CsphRequire(sim, !(!(sc->dx > 0)), "-csph_dx: spacing must be positive, got %g", (double)sc->dx);
  PetscCall(CsphChoice(sim->comm, "-csph_lattice", "Particle lattice", CsphLatticeNames, &lat, NULL));
  sc->lattice = (CsphLattice)lat;
  sc->nbody   = 0;
  PetscCall(PetscOptionsInt("-csph_nbodies", "Number of bodies -csph_body<k>_*", "", sc->nbody, &sc->nbody, NULL));
  if (sim->help && sc->nbody < 1) sc->nbody = 1;
  CsphRequire(sim, !(sc->nbody < 1 || sc->nbody > CSPH_MAX_BODIES), "-csph_nbodies: need 1 to %d bodies, got %" PetscInt_FMT, CSPH_MAX_BODIES, sc->nbody);
  for (PetscInt k = 0; k < sc->nbody; k++) {
    CsphBody *b = &sc->body[k];
    PetscInt  shape = CSPH_SHAPE_RECT, nv;
    char      mname[CSPH_NAME_LEN];
    PetscBool eset;

    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_shape", k));
    PetscCall(CsphChoice(sim->comm, opt, "Body shape", CsphShapeNames, &shape, NULL));
    b->shape = (CsphShape)shape;
    if (b->shape == CSPH_SHAPE_RECT) {
      nv = 4;
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_box", k));
      PetscCall(PetscOptionsRealArray(opt, "Rectangle x0,x1,y0,y1", "", b->box, &nv, &set));
      CsphRequire(sim, !(!set || nv != 4), "%s: a rectangle needs x0,x1,y0,y1", opt);
      CsphRequire(sim, !(!(b->box[1] > b->box[0]) || !(b->box[3] > b->box[2])), "%s: empty rectangle %g,%g,%g,%g", opt, (double)b->box[0], (double)b->box[1], (double)b->box[2], (double)b->box[3]);
      CsphRequire(sim, !(sim->geom == CSPH_GEOM_AXISYMMETRIC && b->box[0] < 0), "%s: r0 = %g < 0 in axisymmetric geometry", opt, (double)b->box[0]);
    } else {
      nv = 2;
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_centre", k));
      PetscCall(PetscOptionsRealArray(opt, "Disk centre x,y", "", b->centre, &nv, &set));
      CsphRequire(sim, !(!set || nv != 2), "%s: a disk needs its centre x,y", opt);
      b->radius = 0;
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_radius", k));
      PetscCall(PetscOptionsReal(opt, "Disk radius", "", b->radius, &b->radius, NULL));
      CsphRequire(sim, !(!(b->radius > 0)), "%s: radius must be positive, got %g", opt, (double)b->radius);
    }
    PetscCall(PetscStrncpy(mname, sc->mat[0].name, sizeof(mname)));
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_material", k));
    PetscCall(PetscOptionsString(opt, "Material name", "", mname, mname, sizeof(mname), NULL));
    PetscCall(MaterialIndex(sim, opt, mname, &b->material));
    b->rho = 0;
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_rho", k));
    PetscCall(PetscOptionsReal(opt, "Density", "", b->rho, &b->rho, NULL));
    CsphRequire(sim, !(!(b->rho > 0)), "%s: density must be positive, got %g", opt, (double)b->rho);
    b->p = 0; b->e = 0;
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_p", k));
    PetscCall(PetscOptionsReal(opt, "Pressure (or give _e)", "", b->p, &b->p, &b->p_given));
    CsphRequire(sim, !(b->p_given && !(b->p > 0)), "%s: pressure must be positive, got %g", opt, (double)b->p);
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_e", k));
    PetscCall(PetscOptionsReal(opt, "Specific internal energy (or give _p)", "", b->e, &b->e, &eset));
    CsphRequire(sim, !(eset && b->p_given), "%s: give either the pressure or the energy of body %" PetscInt_FMT ", not both", opt, k);
    CsphRequire(sim, !(!eset && !b->p_given), "-csph_body%" PetscInt_FMT "_p: body %" PetscInt_FMT " needs a pressure (or _e)", k, k);
    CsphRequire(sim, !(eset && !(b->e >= 0)), "%s: energy must be >= 0, got %g", opt, (double)b->e);
    if (b->p_given) b->e = sc->mat[b->material].eos->energy(&sc->mat[b->material], b->rho, b->p);
    b->vel[0] = b->vel[1] = 0; nv = 2;
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_velocity", k));
    PetscCall(PetscOptionsRealArray(opt, "Velocity ux,uy (Ur,Uz)", "", b->vel, &nv, &set));
    CsphRequire(sim, !(set && nv != 2), "%s: expected 2 components", opt);
    b->wave[0] = b->wave[1] = 0; nv = 2;
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_wave", k));
    PetscCall(PetscOptionsRealArray(opt, "Right-going acoustic wave along x: relative amplitude, wavelength", "", b->wave, &nv, &set));
    CsphRequire(sim, !set || (nv == 2 && b->wave[1] > 0 && PetscAbsReal(b->wave[0]) < 1), "%s: expected amplitude (|A| < 1), wavelength (> 0)", opt);
    b->dx = sc->dx;
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_dx", k));
    PetscCall(PetscOptionsReal(opt, "Particle spacing of this body", "", b->dx, &b->dx, NULL));
    CsphRequire(sim, b->dx > 0, "%s: spacing must be positive, got %g", opt, (double)b->dx);
    b->ncut = CSPH_MAX_BODIES;
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_cut", k));
    PetscCall(PetscOptionsIntArray(opt, "Earlier bodies cut out of this one (indices)", "", b->cut, &b->ncut, &set));
    if (!set) b->ncut = 0;
    for (PetscInt j = 0; j < b->ncut; j++) CsphRequire(sim, b->cut[j] >= 0 && b->cut[j] < k, "%s: body %" PetscInt_FMT " can only cut earlier bodies 0..%" PetscInt_FMT ", got %" PetscInt_FMT, opt, k, k - 1, b->cut[j]);
    for (PetscInt j = 0; j < k; j++) {
      PetscBool cut = PETSC_FALSE;
      for (PetscInt q = 0; q < b->ncut; q++) cut = (PetscBool)(cut || b->cut[q] == j);
      CsphRequire(sim, cut || !CsphBodiesOverlap(&sc->body[j], b), "-csph_body%" PetscInt_FMT "_*: body %" PetscInt_FMT " overlaps body %" PetscInt_FMT " (cut it out with -csph_body%" PetscInt_FMT "_cut %" PetscInt_FMT ")", k, k, j, k, j);
    }
  }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

/* A lattice point of body b is kept unless it lies on the far side of the axis or inside a body
   cut out of b. */
static PetscBool KeepPoint(const CsphSim *sim, const CsphBody *b, PetscReal x, PetscReal y)
{
  if (sim->geom == CSPH_GEOM_AXISYMMETRIC && x <= 0) return PETSC_FALSE;
  for (PetscInt q = 0; q < b->ncut; q++)
    if (CsphBodyContains(&sim->scene.body[b->cut[q]], x, y)) return PETSC_FALSE;
  return PETSC_TRUE;
}

/* Fills the swarm: every rank runs the deterministic lattice and keeps a contiguous block of
   global ids; the first decomposition then moves particles to their owners. */
PetscErrorCode CsphSceneGenerate(CsphSim *sim)
{
  CsphScene      *sc  = &sim->scene;
  const PetscBool axi = sim->geom == CSPH_GEOM_AXISYMMETRIC;
  PetscInt        ntot = 0, nloc, first, last, k = 0, gid = 0;
  PetscReal      *st, *mass, *rho0;
  PetscInt       *mat, *id;

  PetscFunctionBegin;
  for (PetscInt b = 0; b < sc->nbody; b++) {
    PetscInt   n, keep = 0;
    PetscReal *xy;
    PetscCall(CsphBodyLattice(&sc->body[b], sc->lattice, &n, &xy));
    for (PetscInt i = 0; i < n; i++) keep += KeepPoint(sim, &sc->body[b], xy[3 * i], xy[3 * i + 1]);
    PetscCall(PetscFree(xy));
    ntot += keep;
  }
  CsphRequire(sim, !(ntot == 0), "-csph_dx: the bodies hold no particles at spacing %g", (double)sc->dx);
  first = (PetscInt)((ntot * (PetscInt64)sim->rank) / sim->size);
  last  = (PetscInt)((ntot * (PetscInt64)(sim->rank + 1)) / sim->size);
  nloc  = last - first;
  PetscCall(DMSwarmSetLocalSizes(sim->sw, nloc, 16));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  for (PetscInt b = 0; b < sc->nbody; b++) {
    const CsphBody *body = &sc->body[b];
    PetscInt        n;
    PetscReal      *xy;
    PetscCall(CsphBodyLattice(body, sc->lattice, &n, &xy));
    for (PetscInt i = 0; i < n; i++) {
      const PetscReal x = xy[3 * i], y = xy[3 * i + 1], A = xy[3 * i + 2];
      if (!KeepPoint(sim, body, x, y)) continue;
      for (int d = 0; d < 2 && sim->domain.set; d++) {
        const PetscReal v = d ? y : x;
        if ((sim->domain.bc[d][0] != CSPH_BC_NONE && v < sim->domain.lo[d]) || (sim->domain.bc[d][1] != CSPH_BC_NONE && v > sim->domain.hi[d]))
          CsphInputError(sim->comm, "-csph_body%" PetscInt_FMT "_*: body %" PetscInt_FMT " extends outside -csph_domain", b, b);
      }
      if (gid >= first && gid < last) {
        PetscReal *s   = &st[k * CSPH_NSTATE];
        s[CSPH_X]      = x;
        s[CSPH_Y]      = y;
        PetscReal  rho = body->rho, e = body->e, ux = body->vel[0];
        if (body->wave[1] > 0) {
          /* linear acoustic wave: drho = A rho sin, du = A c sin, dP = c^2 drho */
          const CsphMaterial *m = &sc->mat[body->material];
          PetscReal           P, c, sn = body->wave[0] * PetscSinReal(2 * PETSC_PI * x / body->wave[1]);
          CsphMaterialEval(m, body->rho, body->e, &P, &c);
          rho = body->rho * (1 + sn);
          ux += c * sn;
          e = m->eos->energy(m, rho, P + c * c * body->rho * sn);
        }
        s[CSPH_UX]     = ux;
        s[CSPH_UY]     = body->vel[1];
        s[CSPH_EPS]    = -PetscLogReal(rho / body->rho);
        s[CSPH_E]      = e + (sim->energy == CSPH_ENERGY_INTERNAL ? 0.0 : 0.5 * (ux * ux + body->vel[1] * body->vel[1]));
        mass[k]        = rho * A * (axi ? 2.0 * PETSC_PI * x : 1.0);
        rho0[k]        = body->rho;
        mat[k]         = body->material;
        id[k]          = gid;
        k++;
      }
      gid++;
    }
    PetscCall(PetscFree(xy));
  }
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  sim->nglobal = ntot;
  PetscFunctionReturn(0);
}
