/* Physics options: every choice through its registry (include/csph/physics.h). */
#include <csph/physics.h>
#include <csph/options.h>

const char *CsphStrainNames[]     = {"contact", "split", NULL};
const char *CsphAxisEnergyNames[] = {"blend", "exchange", NULL};
const char *CsphCapWeightNames[]  = {"own", "held", NULL};
const char *CsphContactZNames[]   = {"reconstructed", "own", NULL};
const char *CsphAnisoFormNames[]  = {"pairline", "gradient", NULL};

PetscErrorCode CsphPhysicsSetFromOptions(MPI_Comm comm, CsphPhysics *ph)
{
  char         name[64];
  PetscInt     energy = CSPH_ENERGY_DUAL;
  CsphCreateFn create = NULL;

  PetscFunctionBegin;
  PetscCall(CsphGeometryRegisterAll());
  PetscCall(CsphSchemeRegisterAll());
  PetscCall(CsphRiemannRegisterAll());
  PetscCall(CsphKernelRegisterAll());
  PetscCall(CsphLimiterRegisterAll());
  PetscOptionsBegin(comm, NULL, "csph physics", "csph");
  PetscCall(CsphOptionsRegistry("-csph_geometry",
                                CSPH_DIM == 2 ? "Geometry (cartesian3d: csph starts csph3d, its 3-D build)"
                                              : "Geometry (planar, axisymmetric: csph3d starts csph, its 2-D build)",
                                CsphGeometryList, CSPH_DIM == 2 ? "axisymmetric" : "cartesian3d", name, sizeof(name),
                                &create));
  PetscCall((*create)(&ph->geom));
  PetscCall(CsphOptionsRegistry("-csph_scheme", "Contact scheme (pair factor of eqs. 12-14)", CsphSchemeList,
                                "harmonic", name, sizeof(name), &create));
  PetscCall((*create)(&ph->scheme));
  ph->pair = ph->geom->pair_scheme(&ph->scheme);
  PetscCall(CsphOptionsRegistry("-csph_riemann",
                                "Contact solver: acoustic, shock (two-shock: impedance rho (c + s w) on each wave that "
                                "compresses, w its velocity jump)",
                                CsphRiemannList, "shock", name, sizeof(name), &create));
  PetscCall((*create)(&ph->riemann));
  PetscCall(CsphOptionsReal("-csph_shock_s",
                            "Slope s of the shock Hugoniot U_s = c + s u_p (-csph_riemann shock); 0: the material's "
                            "own (gamma + 1)/2 for a gas",
                            0.0, &ph->shock_s, CSPH_NONNEGATIVE, NULL));
  PetscCall(
    CsphOptionsRegistry("-csph_kernel", "Smoothing kernel", CsphKernelList, "cubic", name, sizeof(name), &create));
  PetscCall((*create)(&ph->kernel));
  PetscCall(CsphOptionsReal("-csph_eta",
                            "Smoothing length factor: h = eta sqrt(S), S the particle cross-section (1.35: the "
                            "strained lattice's kernel sum within 0.1 %, docs/method-notes.md 7e)",
                            1.35, &ph->eta, CSPH_RANGE(0.5, 4.0, PETSC_TRUE, PETSC_TRUE), NULL));
  PetscCall(CsphOptionsReal("-csph_h_max",
                            "Largest smoothing length (near-vacuum particles would otherwise reach everything)",
                            PETSC_MAX_REAL, &ph->h_max, CSPH_POSITIVE, NULL));
  ph->cap_weight = CSPH_CAP_OWN;
  PetscCall(CsphOptionsChoice("-csph_h_max_weight",
                              "Weight of a particle at -csph_h_max in the kernel sums: own (its volume m/(g rho)) or "
                              "held (the volume its h holds, its rates scaled: conservative, and a density floor "
                              "m/(g r (h_max/eta)^2); docs/method-notes.md 17)",
                              CsphCapWeightNames, &ph->cap_weight, NULL));
  PetscCall(CsphOptionsReal("-csph_axis_zone",
                            "Near-axis zone r < zone h where parshikov2000 is used (units of h; >= 2, the kernel "
                            "support, so axis ghosts only meet the parshikov2000 scheme)",
                            3.0, &ph->axis_zone, CSPH_RANGE(2.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE), NULL));
  PetscCall(CsphOptionsReal("-csph_axis_blend",
                            "Width of the blend from parshikov2000 to the conservative scheme (units of h)", 1.0,
                            &ph->axis_blend, CSPH_POSITIVE, NULL));
  /* defaults: MUSCL + correction, the most accurate per unit run time (docs/results.md) */
  ph->reconstruction = CSPH_RECON_MUSCL;
  PetscCall(CsphOptionsChoice("-csph_reconstruction",
                              "Contact states: particle values (first order) or MUSCL at the pair midpoint",
                              CsphReconstructionNames, &ph->reconstruction, NULL));
  PetscCall(CsphOptionsRegistry("-csph_limiter", "MUSCL slope limiter", CsphLimiterList, "vanleer", name, sizeof(name),
                                &create));
  PetscCall((*create)(&ph->limiter));
  ph->correction = CSPH_CORR_KGC;
  PetscCall(CsphOptionsChoice("-csph_correction", "Kernel-gradient correction of the contact scheme (eqs. 15-17)",
                              CsphCorrectionNames, &ph->correction, NULL));
  PetscCall(CsphOptionsReal("-csph_kgc_eig_min",
                            "Smallest eigenvalue of the correction matrix L before inversion (free-surface guard)",
                            0.25, &ph->kgc_eig_min, CSPH_RANGE(0.0, 1.0, PETSC_TRUE, PETSC_FALSE), NULL));
  PetscCall(CsphOptionsChoice(
    "-csph_energy",
    "Energy variable of the state: total (E, exactly conserved), internal (e, positive for cold and near-vacuum gas) "
    "or dual (E exactly conserved and e tracked beside it for the pressure of cold or hypersonic gas)",
    CsphEnergyNames, &energy, NULL));
  ph->energy = (CsphEnergyForm)energy;
  PetscCall(CsphOptionsReal(
    "-csph_dual_eta",
    "Dual energy: the pressure takes E - |U|^2/2 where that is at least this fraction of E, else the tracked e", 1e-3,
    &ph->dual_eta, CSPH_RANGE(0.0, 1.0, PETSC_FALSE, PETSC_FALSE), NULL));
  {
    PetscInt strain = CSPH_STRAIN_CONTACT;
    PetscCall(CsphOptionsChoice(
      "-csph_strain",
      "Contact velocity of the strain equation: contact (the talk's U* - U_a, eqs. 12, 15) or split (mean of the "
      "contact states, plus U* - mean exchanged neutrally in the reference volumes: the density jump of a shock)",
      CsphStrainNames, &strain, NULL));
    ph->strain = (CsphStrainForm)strain;
    PetscCall(CsphOptionsReal("-csph_gas_shear",
                              "Shear impedance of a fluid pair's tangential contact problem, as a fraction of each "
                              "particle's own acoustic impedance rho c (0: free slip, the talk's)",
                              2.0, &ph->gas_shear, CSPH_RANGE(0.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE), NULL));
    PetscCall(
      CsphOptionsReal("-csph_volume_relax",
                      "Relax each interior fluid particle's strain toward the volume that tiles its neighbourhood "
                      "(sum_b V_b W_ab = that of the square lattice at this eta) over this many h/c (0: off, "
                      "the talk's)",
                      8.0, &ph->volume_relax, CSPH_RANGE(0.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE), NULL));
  }
  ph->contact_z = CSPH_CONTACT_Z_RECONSTRUCTED;
  PetscCall(
    CsphOptionsChoice("-csph_contact_impedance",
                      "Impedances of the MUSCL pair's contact problem: reconstructed (rho c at the reconstructed "
                      "density) or own (the two particles' own rho c; docs/method-notes.md 7f)",
                      CsphContactZNames, &ph->contact_z, NULL));
  PetscCall(
    CsphOptionsReal("-csph_h_stretch",
                    "A fluid's h reaches its lattice's long spacing sqrt(S) f (f = sigma_max/sqrt(det F) of the "
                    "deformation gradient F it integrates) within 2h/1.76: h = max(eta sqrt(S), 0.88 sqrt(S) f), at "
                    "most this factor times eta sqrt(S) (1: off; needs the gradient pass: docs/method-notes.md 7f)",
                    1.0, &ph->h_stretch, CSPH_RANGE(1.0, 8.0, PETSC_FALSE, PETSC_FALSE), NULL));
  PetscCall(
    CsphOptionsReal("-csph_h_aniso",
                    "Experimental: a fluid's kernel is an ellipse with the axes of the deformation gradient F it "
                    "integrates (ASPH; -csph_h_aniso_form): semi-axes eta sqrt(S) (s1/s2)^(+-1/2) of F's "
                    "singular values s1 >= s2, the ratio at most this value (1: off; 2-D builds; needs the "
                    "correction: docs/method-notes.md 7g)",
                    1.0, &ph->h_aniso, CSPH_RANGE(1.0, 64.0, PETSC_FALSE, PETSC_FALSE), NULL));
  ph->aniso_form = CSPH_ANISO_PAIRLINE;
  PetscCall(CsphOptionsChoice("-csph_h_aniso_form",
                              "Experimental: -csph_h_aniso's pairs take the elliptic kernel's W' along the pair line "
                              "(pairline) or its true gradient with a full, non-symmetric correction matrix (gradient; "
                              "docs/method-notes.md 7g)",
                              CsphAnisoFormNames, &ph->aniso_form, NULL));
  CsphRequire(comm, ph->h_aniso == 1.0 || (ph->correction == CSPH_CORR_KGC && ph->h_stretch == 1.0 && CSPH_DIM == 2),
              "-csph_h_aniso: %g needs -csph_correction kgc, a 2-D build and -csph_h_stretch 1", (double)ph->h_aniso);
  CsphRequire(comm, ph->h_stretch == 1.0 || CsphPhysicsGradients(ph),
              "-csph_h_stretch: %g needs the velocity gradient (-csph_reconstruction muscl or -csph_correction kgc)",
              (double)ph->h_stretch);
  {
    PetscInt ae = CSPH_AXIS_ENERGY_EXCHANGE;
    PetscCall(CsphOptionsChoice("-csph_axis_energy",
                                "Energy and axial-momentum terms of the pairs near the axis: blend (the talk's switch "
                                "to parshikov2000) or exchange (the scheme's own symmetric factor: total energy and "
                                "z-momentum conserved; across a wall r = R the mean weight of the mirror pairs)",
                                CsphAxisEnergyNames, &ae, NULL));
    ph->axis_energy = (CsphAxisEnergy)ae;
  }
  PetscCall(
    CsphOptionsReal("-csph_axis_background",
                    "With -csph_axis_energy exchange: the share of the pressure whose axial force near the "
                    "axis (and across a wall r = R) takes the near-axis scheme's factor (exactly at rest on any "
                    "lattice; the rest takes the symmetric one, which conserves z-momentum); negative: the lowest "
                    "pressure of the state, at least 0 (0: z-momentum conserved exactly)",
                    -1.0, &ph->axis_background, CSPH_RANGE(-1.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE), NULL));
  PetscOptionsEnd();
  PetscCall(CsphMaterialsSetFromOptions(comm, ph->shock_s, &ph->mats));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphPhysicsDestroy(CsphPhysics *ph)
{
  PetscFunctionBegin;
  PetscCall(CsphMaterialsDestroy(&ph->mats));
  PetscFunctionReturn(0);
}

void CsphPhysicsDeriveCtx(const CsphPhysics *ph, const CsphStateLayout *L, CsphDeriveCtx *ctx)
{
  ctx->geom       = ph->geom;
  ctx->scheme     = &ph->scheme;
  ctx->mats       = &ph->mats;
  ctx->layout     = L;
  ctx->eta        = ph->eta;
  ctx->h_max      = ph->h_max;
  ctx->cap_held   = (PetscBool)(ph->cap_weight == CSPH_CAP_HELD);
  ctx->h_stretch  = ph->h_stretch;
  ctx->h_aniso    = ph->h_aniso;
  ctx->axis_zone  = ph->axis_zone;
  ctx->axis_blend = ph->axis_blend;
  ctx->t          = 0.0;
}
