// Corrected SPH gradients (docs/method.md sec. 5) are exact for linear fields: in the bulk, at free
// surfaces and next to the axis (with mirror ghosts).
#include <catch2/catch.hpp>
#include "helpers.hpp"
#include <cmath>

static const char *kBase =
  " -csph_materials gas -csph_material_gas_gamma 1.4 -csph_progress 0 -csph_correction kgc -csph_reconstruction muscl";

// Sets rho, P, U to linear fields through the state (rho via eps, P via E).
struct Linear {
  double        rho[3], P[3], ux[3], uy[3]; // value = c0 + c1 x + c2 y
  static double At(const double c[3], double x, double y) { return c[0] + c[1] * x + c[2] * y; }
};

static void SetLinear(CsphSim *sim, const Linear &f)
{
  State       s = GetState(sim);
  const Slots S(sim);
  for (PetscInt i = 0; i < s.n; i++) {
    PetscReal   *x = &s.x[i * S.bs];
    const double X = x[S.x], Y = x[S.y], rho = Linear::At(f.rho, X, Y), P = Linear::At(f.P, X, Y);
    x[S.ux]  = Linear::At(f.ux, X, Y);
    x[S.uy]  = Linear::At(f.uy, X, Y);
    x[S.eps] = -std::log(rho / sim->rhs.k.rho0[i]);
    x[S.E]   = P / (0.4 * rho) + 0.5 * (x[S.ux] * x[S.ux] + x[S.uy] * x[S.uy]);
  }
  RestoreState(sim, s);
}

// Largest relative error of the corrected gradients over owned particles whose L was not
// clamped; counts the clamped particles that lie deeper than `depth` inside the body.
template <class Inside> static double MaxGradError(CsphSim *sim, const Linear &f, Inside deep, int &clamped_deep)
{
  Rhs(sim); // runs the gradient pass
  double worst       = 0;
  clamped_deep       = 0;
  const double *c[4] = {f.rho, f.P, f.ux, f.uy};
  for (PetscInt i = 0; i < NOwn(sim); i++) {
    const CsphGrad *g = &sim->rhs.gu[i];
    // clamped particles (free-surface guard) are not expected to be exact
    const double det = g->Li[0] * g->Li[2] - g->Li[1] * g->Li[1], tr = g->Li[0] + g->Li[2];
    const double lmax = 0.5 * tr + std::sqrt(0.25 * tr * tr - det + 1e-300);
    if (lmax >= 1.0 / sim->ph.kgc_eig_min * (1 - 1e-12)) {
      clamped_deep += deep(Rec(sim, i).x[0], Rec(sim, i).x[1]);
      continue;
    }
    for (int q = 0; q < 4; q++)
      for (int d = 0; d < 2; d++) {
        const double ex = c[q][1 + d], scale = std::fabs(c[q][1]) + std::fabs(c[q][2]) + 1e-300;
        worst = std::fmax(worst, std::fabs(g->g[q][d] - ex) / scale);
      }
  }
  return worst;
}

TEST_CASE("corrected gradients are exact for linear fields with free surfaces (planar)", "[gradient]")
{
  CsphSim *sim = MakeSim(std::string(kBase) +
                         " -csph_geometry planar -csph_dx 0.02 -csph_lattice hex -csph_nbodies 1 -csph_body0_shape "
                         "disk -csph_body0_centre 0,0 -csph_body0_radius 0.3 -csph_body0_rho 1 -csph_body0_p 1");
  REQUIRE(sim);
  Linear f = {{2, 0.5, -0.3}, {3, -1, 2}, {0.1, 0.7, -0.2}, {-0.4, 0.3, 0.9}};
  SetLinear(sim, f);
  int    clamped;
  double err = MaxGradError(
    sim, f, [](double x, double y) { return std::hypot(x, y) < 0.3 - 0.03; }, clamped);
  INFO("worst relative error " << err << ", clamped particles more than 1.5 dx inside: " << clamped);
  CHECK(clamped == 0); // the guard acts on the outermost surface layer only
  CHECK(err < 1e-11);  // exact up to round-off of the sums
  CsphSimDestroy(&sim);
}

TEST_CASE("corrected gradients are exact next to the axis for fields the mirror keeps linear", "[gradient][axis]")
{
  // scalars linear in z and U^r odd in r (U^r = a r), as regular axisymmetric fields are
  CsphSim *sim = MakeSim(std::string(kBase) + " -csph_geometry axisymmetric -csph_dx 0.01 -csph_nbodies 1 "
                                              "-csph_body0_box 0,0.2,0,0.2 -csph_body0_rho 1 -csph_body0_p 1");
  REQUIRE(sim);
  Linear f = {{2, 0, -0.3}, {3, 0, 2}, {0, 0.7, 0}, {-0.4, 0, 0.9}};
  SetLinear(sim, f);
  int    clamped;
  double err = MaxGradError(
    sim, f, [](double r, double z) { return r < 0.2 - 0.015 && z > 0.015 && z < 0.185; }, clamped);
  INFO("worst relative error " << err << ", clamped particles more than 1.5 dx inside: " << clamped);
  CHECK(clamped == 0); // the axis (mirror ghosts) never needs the guard
  CHECK(err < 1e-11);
  CsphSimDestroy(&sim);
}
