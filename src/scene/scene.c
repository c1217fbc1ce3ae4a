/* Scene set-up from the options database: bodies and lattice (cases/NAME.opts). */
#include <csph/scene.h>
#include <csph/options.h>
#include <string.h>
#include <math.h>

const char *CsphShapeNames[]   = {"rect", "disk", "cylinder", NULL};
const char *CsphLatticeNames[] = {"square", "hex", NULL};

/* squared distance from x to the rectangle (0 inside) */
static PetscReal RectDist2(const CsphBody *a, const PetscReal x[CSPH_DIM])
{
  PetscReal d[CSPH_DIM];
  for (int k = 0; k < CSPH_DIM; k++) d[k] = PetscMin(PetscMax(x[k], a->box[2 * k]), a->box[2 * k + 1]) - x[k];
  return CsphDot(d, d);
}

/* a cylinder is tested by its box (it can only report an overlap that is not there) */
PetscBool CsphBodiesOverlap(const CsphBody *a, const CsphBody *b)
{
  if (a->shape == CSPH_SHAPE_CYLINDER || b->shape == CSPH_SHAPE_CYLINDER) {
    CsphBody ra = *a, rb = *b;
    if (ra.shape == CSPH_SHAPE_CYLINDER) ra.shape = CSPH_SHAPE_RECT;
    if (rb.shape == CSPH_SHAPE_CYLINDER) rb.shape = CSPH_SHAPE_RECT;
    return CsphBodiesOverlap(&ra, &rb);
  }
  if (a->shape == CSPH_SHAPE_DISK && b->shape == CSPH_SHAPE_RECT) return CsphBodiesOverlap(b, a);
  if (a->shape == CSPH_SHAPE_RECT && b->shape == CSPH_SHAPE_RECT) {
    for (int k = 0; k < CSPH_DIM; k++)
      if (!(PetscMin(a->box[2 * k + 1], b->box[2 * k + 1]) > PetscMax(a->box[2 * k], b->box[2 * k])))
        return PETSC_FALSE;
    return PETSC_TRUE;
  }
  if (a->shape == CSPH_SHAPE_DISK) {
    PetscReal d[CSPH_DIM];
    for (int k = 0; k < CSPH_DIM; k++) d[k] = a->centre[k] - b->centre[k];
    return CsphDot(d, d) < (a->radius + b->radius) * (a->radius + b->radius) ? PETSC_TRUE : PETSC_FALSE;
  }
  return RectDist2(a, b->centre) < b->radius * b->radius ? PETSC_TRUE : PETSC_FALSE; /* rect a, disk b */
}

/* squared distance of x from a cylinder's axis */
static PetscReal AxisDist2(const CsphBody *b, const PetscReal x[CSPH_DIM])
{
  PetscReal s = 0.0;
  for (int k = 0; k < CSPH_DIM - 1; k++) s += (x[k] - b->centre[k]) * (x[k] - b->centre[k]);
  return s;
}

PetscBool CsphBodyContains(const CsphBody *b, const PetscReal x[CSPH_DIM])
{
  if (b->shape != CSPH_SHAPE_DISK) {
    for (int k = 0; k < CSPH_DIM; k++)
      if (!(x[k] >= b->box[2 * k] && x[k] < b->box[2 * k + 1])) return PETSC_FALSE;
    return b->shape == CSPH_SHAPE_RECT || AxisDist2(b, x) < b->radius * b->radius ? PETSC_TRUE : PETSC_FALSE;
  }
  PetscReal d[CSPH_DIM];
  for (int k = 0; k < CSPH_DIM; k++) d[k] = x[k] - b->centre[k];
  for (int k = 0; k < CSPH_DIM && b->clip; k++)
    if (!(x[k] >= b->box[2 * k] && x[k] < b->box[2 * k + 1])) return PETSC_FALSE;
  return CsphDot(d, d) < b->radius * b->radius ? PETSC_TRUE : PETSC_FALSE;
}

/* The shape of a graded lattice's shell edge E (|x - c|_inf of its square): q = 1/p of the superellipse
   |x|^p + |y|^p = 1, 0 the square, 1/2 the circle; round (1/2) out to R1, square from R2, between them q
   falls as a cosine of ln E (a smooth change of the cells' shape, whose rate ln(sqrt 2) / (shells over the
   ramp) is then the same at every shell). */
static PetscReal GradeShape(const CsphBody *b, PetscReal E)
{
  const PetscReal R1 = b->grade[3], R2 = b->grade[4];
  if (R2 <= 0 || E >= R2) return 0.0;
  if (E <= R1) return 0.5;
  return 0.25 * (1 + PetscCosReal(PETSC_PI * PetscLogReal(E / R1) / PetscLogReal(R2 / R1)));
}

#define GRADE_NT 4096 /* angles per quadrant of the shape tables */

/* Radius rho(phi) of the shape q scaled to enclose the area of its unit square (1 per quadrant) at the
   angles phi_j = j pi / (2 NT), and G(phi_j), the part of that area within phi_j (trapezoids). */
static void GradeShapeTable(PetscReal q, PetscReal *rho, PetscReal *G)
{
  const PetscReal dphi = 0.5 * PETSC_PI / GRADE_NT;
  for (PetscInt j = 0; j <= GRADE_NT; j++) {
    const PetscReal c = PetscCosReal(j * dphi), s = PetscSinReal(j * dphi);
    const PetscReal M = PetscMax(c, s), m = PetscMin(c, s);
    rho[j] = q > 0 ? 1 / (M * PetscPowReal(1 + PetscPowReal(m / M, 1 / q), q)) : 1 / M;
  }
  G[0] = 0;
  for (PetscInt j = 1; j <= GRADE_NT; j++) G[j] = G[j - 1] + 0.25 * dphi * (rho[j - 1] * rho[j - 1] + rho[j] * rho[j]);
  const PetscReal scale = 1 / PetscSqrtReal(G[GRADE_NT]);
  for (PetscInt j = 0; j <= GRADE_NT; j++) {
    rho[j] *= scale;
    G[j] /= G[GRADE_NT];
  }
}

/* The graded lattice (2-D): square shells |x - c|_inf = R about the centre. Out to R0 they are the
   square lattice of spacing dx anchored at the centre (shell k: R = (k + 1/2) dx, in each quadrant
   k + 1 points on the side x = R, corner included, and k on the side y = R); beyond R0 the shells
   keep the count of the shell at R0 while their width grows as dx R / R0 (R_{k+1} edges grow by
   1 + dx / R0), so the spacing grows alike along and across them, without a seam at R0, and the
   points nearest the lines through the centre along x and y stay half a spacing from them (an axis
   or a mirror there sees the lattice it expects). Each point stands for its share of the shell's
   area (docs/method-notes.md 14). With R1, R2 the shells' edges are the curves of GradeShape, each
   enclosing its square's area, so every shell and every point keeps its area; a shell's points sit at
   equal shares of its area, midway between its edges along their ray (round shells: the concentric map
   of Shirley & Chiu 1997, J. Graphics Tools 2(3), 45; the spacing then follows |x - c| instead of
   |x - c|_inf, and square edges again from R2 fit the walls). Bodies that share the centre and the
   radii share the lattice: a charge and the air around it fit together. Appends the points of body b. */
static PetscErrorCode GradedPoints(const CsphBody *b, PetscInt *n, PetscInt *cap, PetscReal **pts)
{
  const PetscReal *c = b->grade, R0 = b->grade[2];
  const PetscInt   K  = PetscMax(1, (PetscInt)round(R0 / b->dx));
  const PetscReal  dr = R0 / K, a = dr / R0, dphi = 0.5 * PETSC_PI / GRADE_NT;
  const PetscBool  shaped = b->grade[4] > 0 ? PETSC_TRUE : PETSC_FALSE;
  PetscReal        Rmax = 0.0, *tab = NULL, *rho0 = NULL, *G0 = NULL, *rho1 = NULL, *G1 = NULL, q0 = -1;

  PetscFunctionBegin;
  if (b->shape == CSPH_SHAPE_DISK)
    Rmax = PetscMax(PetscAbsReal(b->centre[0] - c[0]), PetscAbsReal(b->centre[1] - c[1])) + b->radius;
  else
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++)
        Rmax = PetscMax(Rmax, PetscMax(PetscAbsReal(b->box[i] - c[0]), PetscAbsReal(b->box[2 + j] - c[1])));
  /* a shell that is not square lies between its edge E and sqrt 2 E from the centre: none beyond sqrt 2 Rmax is needed
   */
  if (shaped && Rmax <= b->grade[4]) Rmax *= PETSC_SQRT2;
  if (shaped) {
    PetscCall(PetscMalloc1(4 * (GRADE_NT + 1), &tab));
    rho0 = tab, G0 = tab + GRADE_NT + 1, rho1 = tab + 2 * (GRADE_NT + 1), G1 = tab + 3 * (GRADE_NT + 1);
  }
  for (PetscInt k = 0;; k++) {
    const PetscReal E  = k < K ? k * dr : R0 * PetscPowReal(1 + a, (PetscReal)(k - K));
    const PetscReal E1 = k < K ? (k + 1) * dr : E * (1 + a), R = 0.5 * (E + E1);
    const PetscInt  m  = k < K ? k + 1 : K; /* points on the side x = R of a quadrant, corner included */
    const PetscReal sp = R / (m - 0.5), A = (E1 * E1 - E * E) / (2 * m - 1);
    const PetscReal qa = shaped ? GradeShape(b, E) : 0, qb = shaped ? GradeShape(b, E1) : 0;
    if (E >= Rmax) break;
    if (qa > 0 || qb > 0) { /* the tables of the two edges (the outer one's becomes the next shell's inner) */
      if (qa != q0) GradeShapeTable(qa, rho0, G0);
      else {
        PetscReal *t;
        t = rho0, rho0 = rho1, rho1 = t;
        t = G0, G0 = G1, G1 = t;
      }
      GradeShapeTable(qb, rho1, G1);
      q0 = qb;
    }
    for (PetscInt q = 0; q < 4 * (2 * m - 1); q++) { /* quadrant, then the side x = R, then y = R */
      const PetscInt  quad = q / (2 * m - 1), j = q % (2 * m - 1);
      const PetscReal sx = quad & 1 ? -1.0 : 1.0, sy = quad & 2 ? -1.0 : 1.0;
      PetscReal       x[CSPH_DIM];
      /* not square: point i from the x-axis has (i + 1/2) / (2m - 1) of the shell's area within its angle */
      if (qa > 0 || qb > 0) {
        const PetscInt  i = j < m ? j : 3 * m - 2 - j;
        const PetscReal f = (i + 0.5) / (2 * m - 1), w0 = E * E / (E1 * E1 - E * E), w1 = E1 * E1 / (E1 * E1 - E * E);
        PetscInt        jt = 0, hi = GRADE_NT; /* F(phi_jt) <= f < F(phi_hi) */
        while (hi - jt > 1) {
          const PetscInt mid = (jt + hi) / 2;
          if (w1 * G1[mid] - w0 * G0[mid] <= f) jt = mid;
          else hi = mid;
        }
        const PetscReal Fa = w1 * G1[jt] - w0 * G0[jt], Fb = w1 * G1[jt + 1] - w0 * G0[jt + 1],
                        t   = (f - Fa) / (Fb - Fa);
        const PetscReal phi = (jt + t) * dphi;
        const PetscReal r   = 0.5 * (E * ((1 - t) * rho0[jt] + t * rho0[jt + 1]) +
                                   E1 * ((1 - t) * rho1[jt] + t * rho1[jt + 1]));
        x[0]                = c[0] + sx * r * PetscCosReal(phi);
        x[1]                = c[1] + sy * r * PetscSinReal(phi);
      } else {
        x[0] = c[0] + sx * (j < m ? R : (j - m + 0.5) * sp);
        x[1] = c[1] + sy * (j < m ? (j + 0.5) * sp : R);
      }
      if (!CsphBodyContains(b, x)) continue;
      if (*n == *cap) {
        PetscReal *p;
        *cap = 2 * *cap + 1024;
        PetscCall(PetscMalloc1((CSPH_DIM + 1) * *cap, &p));
        PetscCall(PetscArraycpy(p, *pts, (CSPH_DIM + 1) * *n));
        PetscCall(PetscFree(*pts));
        *pts = p;
      }
      (*pts)[(CSPH_DIM + 1) * *n]     = x[0];
      (*pts)[(CSPH_DIM + 1) * *n + 1] = x[1];
      (*pts)[(CSPH_DIM + 1) * *n + 2] = A;
      (*n)++;
    }
  }
  PetscCall(PetscFree(tab));
  PetscFunctionReturn(0);
}

/* Lattice points of a body and the measure each stands for. Rectangles are tiled exactly
   (spacing adjusted to fit a whole number of rows); cylinders tile their box and keep the points
   within their radius; disks keep the lattice points inside. The
   hex lattice shifts alternate rows of x by a quarter spacing each way. */
PetscErrorCode CsphBodyLattice(const CsphBody *b, CsphLattice lat, PetscInt *n, PetscReal **pts)
{
  const PetscReal rowf = lat == CSPH_LATTICE_HEX ? 0.5 * PetscSqrtReal(3.0) : 1.0;
  PetscReal       x0[CSPH_DIM], s[CSPH_DIM], A = 1.0;
  PetscInt        nc[CSPH_DIM], total = 1, k = 0;

  PetscFunctionBegin;
  for (int d = 0; d < CSPH_DIM; d++) {
    const PetscReal f = d == 1 ? rowf : 1.0;
    if (b->shape != CSPH_SHAPE_DISK) {
      const PetscReal L = b->box[2 * d + 1] - b->box[2 * d];
      nc[d]             = PetscMax(1, (PetscInt)round(L / (d == 1 ? b->dx * rowf : b->dx)));
      s[d]              = L / nc[d];
      x0[d]             = b->box[2 * d];
    } else {
      s[d]  = d == 0 ? b->dx : b->dx * f;
      nc[d] = 2 * (PetscInt)PetscCeilReal(b->radius / s[d]) + 2;
      x0[d] = b->centre[d] - 0.5 * nc[d] * s[d];
    }
    total *= nc[d];
  }
  for (int d = 0; d < CSPH_DIM; d++) A = d ? A * s[d] : s[d];
  if (b->grade[2] > 0) total = 0; /* the square shells instead */
  PetscCall(PetscMalloc1((CSPH_DIM + 1) * total + 1, pts));
  for (PetscInt c = 0; c < total; c++) {
    PetscInt  idx[CSPH_DIM], rem = c;
    PetscReal x[CSPH_DIM];
    for (int d = 0; d < CSPH_DIM; d++) {
      idx[d] = rem % nc[d];
      rem /= nc[d];
    }
    for (int d = 0; d < CSPH_DIM; d++) x[d] = x0[d] + (idx[d] + 0.5) * s[d];
    if (lat == CSPH_LATTICE_HEX) x[0] = x0[0] + (idx[0] + 0.5) * s[0] + (idx[1] % 2 ? 0.25 : -0.25) * s[0];
    if (b->shape == CSPH_SHAPE_DISK) {
      PetscReal r[CSPH_DIM];
      for (int d = 0; d < CSPH_DIM; d++) r[d] = x[d] - b->centre[d];
      if (CsphDot(r, r) >= b->radius * b->radius) continue;
    }
    if (b->shape == CSPH_SHAPE_CYLINDER && !(AxisDist2(b, x) < b->radius * b->radius)) continue;
    if (!CsphBodyContains(b, x)) continue;
    for (int d = 0; d < CSPH_DIM; d++) (*pts)[(CSPH_DIM + 1) * k + d] = x[d];
    (*pts)[(CSPH_DIM + 1) * k + CSPH_DIM] = A;
    k++;
  }
  *n = k;
  if (b->grade[2] > 0) PetscCall(GradedPoints(b, n, &total, pts));
  PetscFunctionReturn(0);
}

static PetscErrorCode BodySetFromOptions(PetscOptionItems *PetscOptionsObject, MPI_Comm comm, const CsphGeometry *geom,
                                         const CsphMaterials *mats, CsphScene *sc, PetscInt k)
{
  CsphBody *b     = &sc->body[k];
  PetscInt  shape = CSPH_SHAPE_RECT, nv;
  char      opt[128], mname[CSPH_NAME_LEN];
  PetscBool set, eset, box_set = PETSC_FALSE;

  PetscFunctionBegin;
#define OPT(suffix) PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_body%" PetscInt_FMT "_" suffix, k))
  OPT("shape");
  PetscCall(CsphOptionsChoice(opt, "Body shape", CsphShapeNames, &shape, NULL));
  b->shape = (CsphShape)shape;
  CsphRequire(comm, CSPH_DIM == 3 || b->shape != CSPH_SHAPE_CYLINDER,
              "%s: cylinder is a 3-D shape (in r-z a cylinder is a rect from the axis)", opt);
  if (b->shape != CSPH_SHAPE_DISK) {
    nv = 2 * CSPH_DIM;
    OPT("box");
    PetscCall(CsphOptionsRealArray(opt, CSPH_DIM == 2 ? "Rectangle x0,x1,y0,y1" : "Box x0,x1,y0,y1,z0,z1", b->box, 0,
                                   &nv, CSPH_ANY, &set));
    CsphRequire(comm, set, "%s: a %s needs %s", opt, CsphShapeNames[b->shape],
                CSPH_DIM == 2 ? "x0,x1,y0,y1" : "x0,x1,y0,y1,z0,z1");
    box_set = set;
    for (int d = 0; d < CSPH_DIM; d++)
      CsphRequire(comm, !set || b->box[2 * d + 1] > b->box[2 * d], "%s: empty rectangle", opt);
    CsphRequire(comm, !(geom->axis && set && b->box[0] < 0), "%s: r0 = %g < 0 in axisymmetric geometry", opt,
                (double)b->box[0]);
  }
  b->clip = PETSC_FALSE;
  if (b->shape == CSPH_SHAPE_DISK) {
    nv = 2 * CSPH_DIM;
    OPT("box");
    PetscCall(CsphOptionsRealArray(opt, "Disk: keep only its part inside this box x0,x1,y0,y1 (,z0,z1)", b->box, 0, &nv,
                                   CSPH_ANY, &b->clip));
    for (int d = 0; d < CSPH_DIM; d++)
      CsphRequire(comm, !b->clip || b->box[2 * d + 1] > b->box[2 * d], "%s: empty box", opt);
  }
  if (b->shape != CSPH_SHAPE_RECT) {
    const PetscBool cyl = (PetscBool)(b->shape == CSPH_SHAPE_CYLINDER);
    nv                  = cyl ? CSPH_DIM - 1 : CSPH_DIM;
    OPT("centre");
    PetscCall(
      CsphOptionsRealArray(opt, cyl ? "Cylinder axis x,y" : "Disk centre x,y (,z)", b->centre, 0, &nv, CSPH_ANY, &set));
    CsphRequire(comm, set, "%s: a %s needs its centre", opt, CsphShapeNames[b->shape]);
    OPT("radius");
    PetscCall(CsphOptionsReal(opt, "Disk (cylinder) radius", 0.0, &b->radius, CSPH_POSITIVE, &set));
    CsphRequire(comm, set, "%s: a %s needs its radius", opt, CsphShapeNames[b->shape]);
  }
  PetscCall(PetscStrncpy(mname, mats->mat[0].name, sizeof(mname)));
  OPT("material");
  PetscCall(CsphOptionsName(opt, "Material name", mname, mname, sizeof(mname), NULL));
  PetscCall(CsphMaterialsFind(comm, mats, opt, mname, &b->material));
  OPT("rho");
  PetscCall(CsphOptionsReal(opt, "Density", 0.0, &b->rho, CSPH_POSITIVE, &set));
  CsphRequire(comm, set, "%s: body %" PetscInt_FMT " needs a density", opt, k);
  OPT("p");
  PetscCall(CsphOptionsReal(opt, "Pressure (or give _e)", 0.0, &b->p, CSPH_POSITIVE, &b->p_given));
  OPT("e");
  PetscCall(CsphOptionsReal(opt, "Specific internal energy (or give _p)", 0.0, &b->e, CSPH_NONNEGATIVE, &eset));
  CsphRequire(comm, !(eset && b->p_given),
              "%s: give either the pressure or the energy of body %" PetscInt_FMT ", not both", opt, k);
  CsphRequire(comm, eset || b->p_given,
              "-csph_body%" PetscInt_FMT "_p: body %" PetscInt_FMT " needs a pressure (or _e)", k, k);
  if (b->p_given) {
    const CsphMaterial *m = &mats->mat[b->material];
    b->e                  = m->ops.energy(m, b->rho, b->p);
  }
  for (int d = 0; d < CSPH_DIM; d++) b->vel[d] = 0;
  nv = CSPH_DIM;
  OPT("velocity");
  PetscCall(CsphOptionsRealArray(opt, CSPH_DIM == 2 ? "Velocity ux,uy (Ur,Uz)" : "Velocity ux,uy,uz", b->vel, 0, &nv,
                                 CSPH_ANY, NULL));
  b->wave[0] = b->wave[1] = 0;
  nv                      = 2;
  OPT("wave");
  PetscCall(CsphOptionsRealArray(opt, "Right-going acoustic wave along x: relative amplitude, wavelength", b->wave, 0,
                                 &nv, CSPH_ANY, &set));
  CsphRequire(comm, !set || (b->wave[1] > 0 && PetscAbsReal(b->wave[0]) < 1),
              "%s: expected amplitude (|A| < 1), wavelength (> 0)", opt);
  b->radial[0] = b->radial[1] = 0;
  nv                          = 2;
  OPT("radial_velocity");
  PetscCall(CsphOptionsRealArray(opt, "Radial velocity U_r += v R / r (incompressible collapse): v, R", b->radial, 0,
                                 &nv, CSPH_ANY, &set));
  CsphRequire(comm, !set || (nv == 2 && b->radial[1] > 0), "%s: expected velocity, radius (> 0)", opt);
  b->pulse[0] = b->pulse[1] = b->pulse[2] = b->pulse[3] = 0;
  nv                                                    = 4;
  OPT("pulse");
  PetscCall(CsphOptionsRealArray(opt, "Velocity pulse U_k += A exp(-((x - x0)/w)^2): A, x0, w, k", b->pulse, 0, &nv,
                                 CSPH_ANY, &set));
  CsphRequire(comm, !set || (nv == 4 && b->pulse[2] > 0 && (b->pulse[3] == 0 || b->pulse[3] == 1)),
              "%s: expected amplitude, centre, width (> 0), component (0 or 1)", opt);
  b->mode[0] = b->mode[1] = b->mode[2] = 0;
  nv                                   = 3;
  OPT("mode");
  PetscCall(CsphOptionsRealArray(opt, "Standing velocity mode U_k += A sin(2 pi x / lambda): A, lambda, k", b->mode, 0,
                                 &nv, CSPH_ANY, &set));
  CsphRequire(comm, !set || (nv == 3 && b->mode[1] > 0 && (b->mode[2] == 0 || b->mode[2] == 1)),
              "%s: expected amplitude, wavelength (> 0), component (0 or 1)", opt);
  OPT("dx");
  PetscCall(CsphOptionsReal(opt, "Particle spacing of this body", sc->dx, &b->dx, CSPH_POSITIVE, NULL));
  b->grade[2] = b->grade[3] = b->grade[4] = 0;
  nv                                      = 5;
  OPT("grade");
  PetscCall(
    CsphOptionsRealArray(opt,
                         "Graded lattice: shells about x,y, spacing dx out to R0, dx R/R0 beyond, round out to R1 "
                         "and square from R2 (|x|_inf of their squares; default square): x,y,R0[,R1,R2]",
                         b->grade, 3, &nv, CSPH_ANY, &set));
  /* R1 > 0: the ramp's shape falls as a cosine of ln(E/R1) (GradeShape); R1 = 0 made it NaN, read as square */
  CsphRequire(comm, !set || nv == 3 || (nv == 5 && b->grade[3] > 0 && b->grade[4] > b->grade[3]),
              "%s: expected x,y,R0 or x,y,R0,R1,R2 with 0 < R1 < R2", opt);
  CsphRequire(comm, !set || (CSPH_DIM == 2 && b->shape != CSPH_SHAPE_CYLINDER), "%s: the graded lattice is 2-D", opt);
  CsphRequire(comm, !set || b->grade[2] >= 4 * b->dx, "%s: R0 = %g must be at least 4 particle spacings (%g)", opt,
              (double)b->grade[2], (double)(4 * b->dx));
  CsphRequire(comm, !set || sc->lattice == CSPH_LATTICE_SQUARE, "%s: a graded lattice starts from the square one", opt);
  /* a body thinner than its spacing would get particles of a vanishing volume and h */
  for (int d = 0; d < CSPH_DIM && b->shape != CSPH_SHAPE_DISK && box_set; d++)
    CsphRequire(comm, b->box[2 * d + 1] - b->box[2 * d] >= b->dx,
                "-csph_body%" PetscInt_FMT "_box: the rectangle is %g across, less than its particle spacing %g", k,
                (double)(b->box[2 * d + 1] - b->box[2 * d]), (double)b->dx);
  CsphRequire(comm, b->shape == CSPH_SHAPE_RECT || b->radius >= 0.5 * b->dx,
              "-csph_body%" PetscInt_FMT "_radius: %g is less than half the particle spacing %g", k, (double)b->radius,
              (double)b->dx);
  b->ncut = CSPH_MAX_BODIES;
  OPT("cut");
  PetscCall(CsphOptionsIntArray(opt, "Earlier bodies cut out of this one (indices)", b->cut, &b->ncut, 0, k - 1, &set));
  if (!set) b->ncut = 0;
  for (PetscInt j = 0; j < k; j++) {
    PetscBool cut = PETSC_FALSE;
    for (PetscInt q = 0; q < b->ncut; q++) cut = (PetscBool)(cut || b->cut[q] == j);
    CsphRequire(comm, cut || !CsphBodiesOverlap(&sc->body[j], b),
                "-csph_body%" PetscInt_FMT "_*: body %" PetscInt_FMT " overlaps body %" PetscInt_FMT
                " (cut it out with -csph_body%" PetscInt_FMT "_cut %" PetscInt_FMT ")",
                k, k, j, k, j);
  }
#undef OPT
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSceneSetFromOptions(MPI_Comm comm, const CsphGeometry *geom, const CsphMaterials *mats,
                                       CsphScene *sc)
{
  PetscInt  lat = CSPH_LATTICE_SQUARE;
  PetscBool help;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  PetscOptionsBegin(comm, NULL, "csph scene: bodies", "csph");
  PetscCall(
    CsphOptionsReal("-csph_dx", "Particle spacing (default of every body)", 0.01, &sc->dx, CSPH_POSITIVE, NULL));
  PetscCall(CsphOptionsChoice("-csph_lattice", "Particle lattice", CsphLatticeNames, &lat, NULL));
  sc->lattice = (CsphLattice)lat;
  CsphRequire(comm, CSPH_DIM == 2 || sc->lattice == CSPH_LATTICE_SQUARE, "-csph_lattice: hex is a 2-D lattice");
  PetscCall(
    CsphOptionsInt("-csph_nbodies", "Number of bodies -csph_body<k>_*", 0, &sc->nbody, 1, CSPH_MAX_BODIES, NULL));
  if (help && sc->nbody < 1) sc->nbody = 1;
  CsphRequire(comm, sc->nbody >= 1, "-csph_nbodies: need 1 to %d bodies, got %" PetscInt_FMT, CSPH_MAX_BODIES,
              sc->nbody);
  for (PetscInt k = 0; k < sc->nbody; k++) PetscCall(BodySetFromOptions(PetscOptionsObject, comm, geom, mats, sc, k));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

/* A lattice point of body b is kept unless it lies on or beyond the axis or inside a body cut
   out of b. */
static PetscBool KeepPoint(const CsphScene *sc, const CsphGeometry *geom, const CsphBody *b,
                           const PetscReal x[CSPH_DIM])
{
  if (!(geom->radius(x) > 0)) return PETSC_FALSE;
  for (PetscInt q = 0; q < b->ncut; q++)
    if (CsphBodyContains(&sc->body[b->cut[q]], x)) return PETSC_FALSE;
  return PETSC_TRUE;
}

/* Initial state row of a particle of body b at x standing for measure A. */
static void InitialState(const CsphBody *b, const CsphMaterials *mats, const CsphGeometry *geom,
                         const CsphStateLayout *L, const PetscReal x[CSPH_DIM], PetscReal A, PetscReal *s,
                         PetscReal *mass)
{
  PetscReal rho = b->rho, e = b->e, u[CSPH_DIM];
  for (int d = 0; d < CSPH_DIM; d++) u[d] = b->vel[d];
  if (b->wave[1] > 0) {
    /* linear acoustic wave: drho = A rho sin, du = A c sin, dP = c^2 drho */
    const CsphMaterial *m = &mats->mat[b->material];
    PetscReal           P, c, sn = b->wave[0] * PetscSinReal(2 * PETSC_PI * x[0] / b->wave[1]);
    CsphMaterialEval(m, b->rho, b->e, &P, &c);
    rho = b->rho * (1 + sn);
    u[0] += c * sn;
    e = m->ops.energy(m, rho, P + c * c * b->rho * sn);
  }
  /* a velocity field of zero divergence in r-z, U_r = v R / r (Verney's imploding shell) */
  if (b->radial[1] > 0) u[0] += b->radial[0] * b->radial[1] / x[0];
  /* a velocity pulse (waves across interfaces: it splits into two halves running at +-c) */
  if (b->pulse[2] > 0) {
    const PetscReal q = (x[0] - b->pulse[1]) / b->pulse[2];
    u[(int)b->pulse[3]] += b->pulse[0] * PetscExpReal(-q * q);
  }
  /* a standing velocity mode (elastic wave speeds: it oscillates at omega = 2 pi c / lambda) */
  if (b->mode[1] > 0) u[(int)b->mode[2]] += b->mode[0] * PetscSinReal(2 * PETSC_PI * x[0] / b->mode[1]);
  for (PetscInt k = 0; k < L->bs; k++) s[k] = 0.0;
  for (int d = 0; d < CSPH_DIM; d++) {
    s[L->x + d] = x[d];
    s[L->u + d] = u[d];
  }
  s[L->eps] = -PetscLogReal(rho / b->rho);
  s[L->E]   = e + (L->energy == CSPH_ENERGY_INTERNAL ? 0.0 : CsphStateKinetic(L, s));
  if (L->eint >= 0) s[L->eint] = e;
  *mass = rho * A * geom->measure(x);
}

/* when a programmed burn's front, spreading from its point at the detonation speed, reaches x */
static PetscReal LightTime(const CsphBurn *b, const PetscReal x[CSPH_DIM])
{
  PetscReal d[CSPH_DIM];
  if (b->mode != CSPH_BURN_PROGRAMMED) return 0.0;
  for (int k = 0; k < CSPH_DIM; k++) d[k] = b->plane < 0 || b->plane == k ? x[k] - b->point[k] : 0.0;
  return PetscSqrtReal(CsphDot(d, d)) / b->speed;
}

PetscErrorCode CsphSceneGenerate(MPI_Comm comm, const CsphScene *sc, const CsphGeometry *geom,
                                 const CsphMaterials *mats, const CsphDomain *dom, CsphParticles *P)
{
  const CsphStateLayout *L    = &P->layout;
  PetscInt               ntot = 0, nloc, first, last, k = 0, gid = 0;
  PetscMPIInt            rank, size;
  void                  *f[CSPH_NSWARMFIELDS];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  /* the hex lattice alternates the row shift: across a periodic side in y an odd number of rows
     puts two rows with the same shift next to each other (a lattice defect that drives flow) */
  for (PetscInt b = 0; b < sc->nbody && sc->lattice == CSPH_LATTICE_HEX && CsphDomainPeriodic(dom, 1); b++) {
    const CsphBody *body = &sc->body[b];
    if (body->shape != CSPH_SHAPE_RECT || body->box[2] > dom->lo[1] || body->box[3] < dom->hi[1]) continue;
    const PetscInt ny = PetscMax(
      1, (PetscInt)round((body->box[3] - body->box[2]) / (body->dx * 0.5 * PetscSqrtReal(3.0))));
    CsphRequire(
      comm, ny % 2 == 0,
      "-csph_lattice hex: body %" PetscInt_FMT " has %" PetscInt_FMT
      " rows across the periodic y side; the hex lattice needs an even number (adjust -csph_body%" PetscInt_FMT
      "_dx or the box)",
      b, ny, b);
  }
  for (PetscInt b = 0; b < sc->nbody; b++) {
    PetscInt   n;
    PetscReal *pts;
    PetscCall(CsphBodyLattice(&sc->body[b], sc->lattice, &n, &pts));
    for (PetscInt i = 0; i < n; i++) {
      const PetscReal *x = &pts[(CSPH_DIM + 1) * i];
      if (!KeepPoint(sc, geom, &sc->body[b], x)) continue;
      for (int d = 0; d < CSPH_DIM && dom->set; d++)
        if ((dom->bc[d][0] != CSPH_BC_NONE && x[d] < dom->lo[d]) ||
            (dom->bc[d][1] != CSPH_BC_NONE && x[d] > dom->hi[d]))
          CsphInputError(comm, "-csph_body%" PetscInt_FMT "_*: body %" PetscInt_FMT " extends outside -csph_domain", b,
                         b);
      ntot++;
    }
    PetscCall(PetscFree(pts));
  }
  CsphRequire(comm, ntot > 0, "-csph_dx: the bodies hold no particles at spacing %g", (double)sc->dx);
  first = (PetscInt)((ntot * (PetscInt64)rank) / size);
  last  = (PetscInt)((ntot * (PetscInt64)(rank + 1)) / size);
  nloc  = last - first;
  PetscCall(DMSwarmSetLocalSizes(P->sw, nloc, 16));
  PetscCall(CsphParticlesGetFields(P, f));
  for (PetscInt b = 0; b < sc->nbody; b++) {
    const CsphBody *body = &sc->body[b];
    PetscInt        n;
    PetscReal      *pts;
    PetscCall(CsphBodyLattice(body, sc->lattice, &n, &pts));
    for (PetscInt i = 0; i < n; i++) {
      const PetscReal *x = &pts[(CSPH_DIM + 1) * i];
      if (!KeepPoint(sc, geom, body, x)) continue;
      if (gid >= first && gid < last) {
        InitialState(body, mats, geom, L, x, x[CSPH_DIM], (PetscReal *)f[CSPH_FLD_STATE] + k * L->bs,
                     (PetscReal *)f[CSPH_FLD_MASS] + k);
        ((PetscReal *)f[CSPH_FLD_RHO0])[k]    = body->rho;
        ((PetscInt *)f[CSPH_FLD_MATERIAL])[k] = body->material;
        ((PetscInt *)f[CSPH_FLD_ID])[k]       = gid;
        ((PetscReal *)f[CSPH_FLD_LIGHT])[k]   = LightTime(&mats->mat[body->material].burn, x);
        k++;
      }
      gid++;
    }
    PetscCall(PetscFree(pts));
  }
  PetscCall(CsphParticlesRestoreFields(P, f));
  P->nglobal = ntot;
  PetscFunctionReturn(0);
}

void CsphSceneScales(const CsphScene *sc, const CsphMaterials *mats, CsphScales *s)
{
  s->length   = PETSC_MAX_REAL;
  s->velocity = 0.0;
  s->stress   = 0.0;
  for (PetscInt k = 0; k < sc->nbody; k++) {
    const CsphBody *b = &sc->body[k];
    PetscReal       P, c;
    CsphMaterialEval(&mats->mat[b->material], b->rho, b->e, &P, &c);
    s->length   = PetscMin(s->length, b->dx);
    s->velocity = PetscMax(s->velocity, PetscMax(c, 0.0) + PetscSqrtReal(CsphDot(b->vel, b->vel)));
    s->stress   = PetscMax(s->stress, PetscMax(b->rho * c * c, PetscAbsReal(P)));
  }
  if (!(s->velocity > 0)) s->velocity = 1.0;
  if (!(s->stress > 0)) s->stress = 1.0;
}
