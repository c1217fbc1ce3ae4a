find_package(Catch2 2 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(csph_tests test_main.cpp test_kernel.cpp test_riemann.cpp test_scheme.cpp test_gradient.cpp test_units.cpp test_neighbours.cpp test_solid.cpp)
target_link_libraries(csph_tests PRIVATE csph Catch2::Catch2 MPI::MPI_CXX)

# the 3-D build's own unit and scheme tests (test_3d.cpp), linked with the csph3d library
if(TARGET csph3d)
  add_executable(csph_tests3d test_main.cpp test_3d.cpp)
  target_link_libraries(csph_tests3d PRIVATE csph3d Catch2::Catch2 MPI::MPI_CXX)
endif()

set(MPIRUN_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
set(PY /usr/bin/python3)
set(SRC ${CMAKE_SOURCE_DIR})

# unit and scheme tests, serial and on 2 ranks
add_test(NAME unit COMMAND csph_tests)
add_test(NAME unit_mpi2 COMMAND mpiexec -n 2 $<TARGET_FILE:csph_tests> "[uniform],[conservation],[gradient],[neighbours],[solid]")
add_test(NAME unit_mpi3 COMMAND mpiexec -n 3 $<TARGET_FILE:csph_tests> "[uniform],[conservation],[gradient],[neighbours],[solid]")
set_tests_properties(unit unit_mpi2 unit_mpi3 PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")
if(TARGET csph3d)
  add_test(NAME unit3d COMMAND csph_tests3d)
  add_test(NAME unit3d_mpi3 COMMAND mpiexec -n 3 $<TARGET_FILE:csph_tests3d>)
  set_tests_properties(unit3d unit3d_mpi3 PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")
endif()

# cases: run, then check the L1 error against the exact / reference solution
foreach(case sod_planar sod_cylindrical)
  add_test(NAME run_${case} COMMAND mpiexec -n 2 $<TARGET_FILE:csph_exe> -options_file ${SRC}/cases/${case}.opts
           -csph_output ${CMAKE_BINARY_DIR}/test-output/${case} -csph_progress 0)
  set_tests_properties(run_${case} PROPERTIES ENVIRONMENT "${MPIRUN_ENV}" FIXTURES_SETUP ${case})
  add_test(NAME error_${case} COMMAND ${PY} ${SRC}/test/check_error.py ${CMAKE_BINARY_DIR}/test-output/${case})
  set_tests_properties(error_${case} PROPERTIES FIXTURES_REQUIRED ${case})
  # the first-order scheme of eqs. 12-14 keeps its own bound
  add_test(NAME run_${case}_first_order COMMAND mpiexec -n 2 $<TARGET_FILE:csph_exe> -options_file ${SRC}/cases/${case}.opts
           -csph_reconstruction none -csph_correction none -csph_output ${CMAKE_BINARY_DIR}/test-output/${case}_fo -csph_progress 0)
  set_tests_properties(run_${case}_first_order PROPERTIES ENVIRONMENT "${MPIRUN_ENV}" FIXTURES_SETUP ${case}_fo)
  add_test(NAME error_${case}_first_order COMMAND ${PY} ${SRC}/test/check_error.py ${CMAKE_BINARY_DIR}/test-output/${case}_fo first-order)
  set_tests_properties(error_${case}_first_order PROPERTIES FIXTURES_REQUIRED ${case}_fo)
endforeach()

# same answers on 1, 2 and 3 ranks (3 oversubscribed on 2 cores)
foreach(case sod_planar sod_cylindrical)
  add_test(NAME ranks_${case} COMMAND ${SRC}/test/check_ranks.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/${case}.opts ${CMAKE_BINARY_DIR}/test-output/ranks_${case} 1 2 3)
  set_tests_properties(ranks_${case} PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")
endforeach()

# formal order of the default variant on the smooth acoustic wave (two resolutions): measured by
# scripts/convergence acoustic_wave 1.85, 1.90, 2.07 between dx = 0.04 ... 0.005, so 1.8 fails on any
# loss of second order but not on the scatter of the series
add_test(NAME order_acoustic_wave COMMAND ${PY} ${SRC}/test/check_order.py $<TARGET_FILE:csph_exe> ${CMAKE_BINARY_DIR}/test-output/order
         acoustic_wave 0.02,0.01 1.8 inf)
# Sod converges with the defaults of issue 11 (the talk's strain form with the volume relaxation, the
# fluid pairs' shear contact, eta = 1.35; docs/method-notes.md 7e): between dx = 0.0025 and 0.00125
# L1(rho) 1.98e-3 -> 1.14e-3 planar (order 0.79), 1.76e-3 -> 1.05e-3 cylindrical (0.74),
# docs/results.md. Bounds: the issue's order 0.6 and its 1.5e-3 (asked at 0.000625, where they measure
# 6.9e-4 and 6.0e-4, scripts/convergence: too long for ctest)
foreach(case sod_planar sod_cylindrical)
  add_test(NAME order_${case} COMMAND ${PY} ${SRC}/test/check_order.py $<TARGET_FILE:csph_exe>
           ${CMAKE_BINARY_DIR}/test-output/order_${case} ${case} 0.0025,0.00125 0.6 1.5e-3)
endforeach()

# a clustered scene repartitioned mid-run, with an axis corner: same answer on 1 and 3 ranks
add_test(NAME disk_in_gas COMMAND ${SRC}/test/check_disk.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/disk_in_gas.opts ${CMAKE_BINARY_DIR}/test-output/disk)
set_tests_properties(disk_in_gas PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")

# the 3-D build of the same sources (issue 14)
if(CSPH_BUILD_3D)
  add_test(NAME uniform_3d COMMAND ${PY} ${SRC}/test/check_3d.py $<TARGET_FILE:csph3d_exe> ${CMAKE_BINARY_DIR}/test-output/uniform3d)
  # the quarter Taylor bar (JC, symmetry planes, wall), coarse: bit-identical on 1, 2, 3 ranks and
  # after a restart; csph itself starts csph3d for -csph_geometry cartesian3d
  add_test(NAME ranks_taylor3d COMMAND ${SRC}/test/check_ranks.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/taylor_4340_3d.opts
           ${CMAKE_BINARY_DIR}/test-output/ranks_taylor3d 1 2 3 -- -csph_dx 5.08e-4 -csph_t_end 2e-6)
  add_test(NAME restart_taylor3d COMMAND ${SRC}/test/check_restart.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/taylor_4340_3d.opts
           ${CMAKE_BINARY_DIR}/test-output/restart_taylor3d 2e-6 0 -csph_dx 5.08e-4)
  # a 3-D Sod strip against the exact solution (bound and measurements in test/check_error.py)
  add_test(NAME run_sod_3d COMMAND mpiexec -n 2 $<TARGET_FILE:csph_exe> -options_file ${SRC}/cases/sod_planar.opts
           -csph_name sod_3d -csph_geometry cartesian3d -csph_dx 0.01 -csph_domain 0,1,0,0.06,0,0.06 -csph_bc_zlo periodic
           -csph_bc_zhi periodic -csph_body0_box 0,0.5,0,0.06,0,0.06 -csph_body1_box 0.5,1,0,0.06,0,0.06
           -csph_output ${CMAKE_BINARY_DIR}/test-output/sod_3d -csph_progress 0)
  set_tests_properties(run_sod_3d PROPERTIES ENVIRONMENT "${MPIRUN_ENV}" FIXTURES_SETUP sod_3d)
  add_test(NAME error_sod_3d COMMAND ${PY} ${SRC}/test/check_error.py ${CMAKE_BINARY_DIR}/test-output/sod_3d)
  set_tests_properties(error_sod_3d PROPERTIES FIXTURES_REQUIRED sod_3d)
  # two symmetry planes make a quarter of the bar the whole bar, to round-off
  add_test(NAME symmetry_taylor3d COMMAND ${PY} ${SRC}/test/check_symmetry.py $<TARGET_FILE:csph_exe>
           ${SRC}/cases/taylor_4340_3d.opts ${CMAKE_BINARY_DIR}/test-output/symmetry_taylor3d)
  set_tests_properties(ranks_taylor3d restart_taylor3d PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")
  # ParaView opens the 3-D output (XYZ geometry, six stress components) with every field
  add_test(NAME paraview_taylor3d COMMAND pvpython ${SRC}/test/pv_check.py
           ${CMAKE_BINARY_DIR}/test-output/restart_taylor3d/full/taylor_4340_3d.xmf 11
           stress,von_mises,plastic_strain,temperature 3)
  set_tests_properties(paraview_taylor3d PROPERTIES DEPENDS restart_taylor3d)
  # 3-D elastic waves: a standing mode along x in a periodic box 1 x 0.1 x 0.1 at 50 particles per
  # wavelength, longitudinal and shear speed within 0.5 % (measured -0.03 %, -0.08 %)
  add_test(NAME elastic_wave_speeds_3d COMMAND ${PY} ${SRC}/test/check_wave.py $<TARGET_FILE:csph3d_exe>
           ${SRC}/cases/elastic_wave.opts ${CMAKE_BINARY_DIR}/test-output/elastic_wave3d 0.005 -csph_geometry cartesian3d
           -csph_domain 0,1,0,0.1,0,0.1 -csph_bc_zlo periodic -csph_bc_zhi periodic -csph_body0_box 0,1,0,0.1,0,0.1
           -csph_dx 0.02)
endif()

# ParaView opens the output with every field and time
add_test(NAME paraview_sod_planar COMMAND pvpython ${SRC}/test/pv_check.py ${CMAKE_BINARY_DIR}/test-output/sod_planar/sod_planar.xmf 11)
set_tests_properties(paraview_sod_planar PROPERTIES FIXTURES_REQUIRED sod_planar)

# bad input: one-line error naming the option, exit 2, nothing overwritten; -help complete
add_test(NAME bad_input COMMAND ${PY} ${SRC}/test/check_bad_input.py $<TARGET_FILE:csph_exe> ${SRC} ${CMAKE_BINARY_DIR}/test-output/bad)
add_test(NAME help_lists_options COMMAND ${SRC}/test/check_help.sh $<TARGET_FILE:csph_exe> ${SRC})
set_tests_properties(bad_input help_lists_options PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")

# checkpoint / restart: bit-identical continuation on the same and on another rank count
add_test(NAME restart_sod_planar COMMAND ${SRC}/test/check_restart.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/sod_planar.opts ${CMAKE_BINARY_DIR}/test-output/restart 0.2 0 -csph_reconstruction none -csph_correction none)
add_test(NAME restart_rk3bs_basic COMMAND ${SRC}/test/check_restart.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/sod_cylindrical.opts ${CMAKE_BINARY_DIR}/test-output/restart_rk 0.04 1e-9 -ts_type rk -ts_rk_type 3bs -ts_adapt_type basic)
# ... and with the deformation-gradient block of -csph_h_stretch (docs/method-notes.md 7f): 2 and 3 ranks bit-identical
add_test(NAME restart_stretch COMMAND ${SRC}/test/check_restart.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/sod_planar.opts ${CMAKE_BINARY_DIR}/test-output/restart_stretch 0.1 0 -csph_dx 0.005 -csph_h_stretch 2)
set_tests_properties(restart_sod_planar restart_rk3bs_basic restart_stretch PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")

# kill -9 while a checkpoint is written, restart: diagnostics well formed, final state bit-identical
add_test(NAME fault_kill9 COMMAND ${PY} ${SRC}/test/check_fault.py $<TARGET_FILE:csph_exe> ${SRC}/cases/sod_planar.opts ${CMAKE_BINARY_DIR}/test-output/fault)

# failing runs stop cleanly (CFL 5; a bad state inside a step): one message, exit 3, final snapshot, a checkpoint of a checked state that restarts
add_test(NAME failure COMMAND ${SRC}/test/check_failure.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/sod_planar.opts ${CMAKE_BINARY_DIR}/test-output/failure)
set_tests_properties(failure PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")

# reduced-size extreme cases that the code survives (the full suite: scripts/stability_report)
foreach(case toro3 toro123 toro123_full water_air noh_cylindrical sedov_cylindrical leblanc leblanc_full axis_inflow)
  add_test(NAME extreme_${case} COMMAND ${PY} ${SRC}/test/check_extreme.py ${CMAKE_BINARY_DIR} ${case})
endforeach()

# density behind a strong shock (Noh, planar and cylindrical, at the committed dx = 0.005 and at
# 0.0025): the mean over 0.3-0.8 of the shock position within 2 % of the exact 4 and 16. Measured
# -0.20 % and -0.09 % (planar), -0.40 % and -0.21 % (cylindrical), docs/results.md; the talk's strain
# form without the volume relaxation (-csph_volume_relax 0) is 25 % short at every resolution.
foreach(case noh_planar noh_cylindrical)
  add_test(NAME plateau_${case} COMMAND ${PY} ${SRC}/test/check_plateau.py $<TARGET_FILE:csph_exe> ${SRC}/cases/${case}.opts
           ${CMAKE_BINARY_DIR}/test-output/plateau_${case} 0.02)
  add_test(NAME plateau_${case}_fine COMMAND ${PY} ${SRC}/test/check_plateau.py $<TARGET_FILE:csph_exe> ${SRC}/cases/${case}.opts
           ${CMAKE_BINARY_DIR}/test-output/plateau_${case}_fine 0.02 -csph_dx 0.0025)
endforeach()

# the strained lattice's shear mode behind Sod's shock (docs/method-notes.md 7d): planar Sod at dx
# 0.00125, free slip (-csph_gas_shear 0) and the default 2. Measured u_y std 2.1e-4 and 2.1e-9 at
# t = 0.2, L1(rho) 1.41e-3 and 1.14e-3 (at 0.0025 the free-slip mode has not grown yet: 2.5e-10): the
# bounds 3e-5 (the instability is there without it), 1e-8 (the shear contact holds it 5 decades
# lower) and the issue's 1.5e-3
add_test(NAME sod_shear COMMAND ${PY} ${SRC}/test/check_shear.py $<TARGET_FILE:csph_exe> ${SRC}/cases/sod_planar.opts
         ${CMAKE_BINARY_DIR}/test-output/sod_shear 0.00125 2 3e-5 1e-8 1.5e-3)

# elastic waves (issue 12): a standing longitudinal and a shear mode in a periodic solid oscillate
# at c_l and c_s within 1 % (the issue's bound; measured +0.01 % and -0.02 % at 100 particles per
# wavelength, MUSCL + correction)
add_test(NAME elastic_wave_speeds COMMAND ${PY} ${SRC}/test/check_wave.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/elastic_wave.opts ${CMAKE_BINARY_DIR}/test-output/elastic_wave 0.01)

# Verney collapse (issue 12): the Be shell's inner radius at rest against the analytic 4.0 cm at
# dx = 1 and 0.5 mm. Measured +7.0 %, +3.5 %, +1.6 % at 1, 0.5, 0.25 mm (scripts/verney, first
# order): the bound is 4.5 % at 0.5 mm and a fall of at least 1.5 times per halving; the harmonic
# scheme's total energy within 1e-12 (measured 2e-15)
add_test(NAME verney_radius COMMAND ${PY} ${SRC}/scripts/verney --exe $<TARGET_FILE:csph_exe> --dx 1e-3,5e-4
         --schemes harmonic --check 0.045 --out ${CMAKE_BINARY_DIR}/test-output/verney)
set_tests_properties(verney_radius PROPERTIES FIXTURES_SETUP verney)
# ... and ParaView opens a solid's output with its stress fields
add_test(NAME paraview_verney COMMAND pvpython ${SRC}/test/pv_check.py
         ${CMAKE_BINARY_DIR}/test-output/verney/harmonic_1e-3/verney_cylindrical.xmf 51
         stress,von_mises,plastic_strain,temperature)
set_tests_properties(paraview_verney PROPERTIES FIXTURES_REQUIRED verney)

# a plane longitudinal pulse through a steel | PMMA interface (issue 13): the transmitted and
# reflected velocity integrals against the exact acoustic coefficients T = 2 Z1/(Z1 + Z2),
# R = (Z1 - Z2)/(Z1 + Z2) within 2 % (the issue's bound; measured +0.02 % and 0.00 %)
add_test(NAME interface_steel_pmma COMMAND ${PY} ${SRC}/test/check_interface.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/interface_steel_pmma.opts ${CMAKE_BINARY_DIR}/test-output/interface 0.02)

# a TNT detonation, programmed burn + JWL (issue 15): piston-supported, the plateau is the CJ state
# (measured -0.08 % in P, -0.01 % in rho at dx 0.25 mm, -0.06 %/-0.02 % at 0.125 mm; bound 1 %, the
# issue asks 5 %); the front within 2 dx and a gauge in the plateau; charge at rest on the wall, the
# wall plateau against the CJ isentrope's (measured -0.20 %, -0.11 % at 0.125 mm; bound 1 %)
add_test(NAME detonation_cj COMMAND ${PY} ${SRC}/test/check_detonation.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/detonation_planar.opts ${CMAKE_BINARY_DIR}/test-output/detonation_cj 0.01)
add_test(NAME detonation_wall COMMAND ${PY} ${SRC}/test/check_detonation.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/detonation_planar.opts ${CMAKE_BINARY_DIR}/test-output/detonation_wall 0.01
         -csph_body0_velocity 0,0)

# uniaxial compaction of sand (issue 15): P-alpha + Drucker-Prager onto a wall. Every particle's
# pressure on the model's own loading/unloading curves to 1e-9; the plateau against the jump conditions
# on the crush curve and the yield cone (measured +0.15 % rho, -0.33 % P, -0.37 % axial stress at dx 0.5 mm
# and the same at 0.25 mm: the shock's density overshoot of 1.2e-4, locked in by the irreversible crush,
# unloads along the stiff elastic line; bound 1 %); front speed -0.56 % (bound 2 %)
add_test(NAME compaction COMMAND ${PY} ${SRC}/test/check_compaction.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/compaction_planar.opts ${CMAKE_BINARY_DIR}/test-output/compaction 0.01)

# a plane of symmetry makes half an r-z scene the whole one: a charge in a sand sphere on the graded lattice, the half
# z > 0 against the whole sphere to round-off at 20 us, and a rigid wall at z = 0 measurably not (docs/method-notes.md 4)
add_test(NAME symmetry_rz COMMAND ${PY} ${SRC}/test/check_symmetry_rz.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/sand_sphere.opts ${CMAKE_BINARY_DIR}/test-output/symmetry_rz)

# a short free-air blast (issue 15): 1 kg TNT in r-z reduced to 1.2 m, one gauge at Z = 1 on the 45-degree
# ray; the run must finish (it failed at 1.03 ms before the near-axis fixes of docs/method-notes.md 16)
# and the gauge report arrival, peak and impulse. Peak measured -28.8 % against Kingery-Bulmash at this
# size with the plane z = 0 a plane of symmetry (-34.3 % with it a wall), the defaults of 2026-12-24 and the
# nearest-particle reading (-40.0 % with the Shepard reading and a wall, whose
# peak was a later hump of the fireball's large particles, not the front; -49.5 % before those defaults; 2.8
# particles per charge radius; the issue's 15 % is scripts/blast's goal at finer sizes): the 50 % bound guards
# the magnitude, not that goal (-42 ... -50 % with dx changed by 1.3 % under Shepard: the sampled peak of a
# front three spacings wide)
add_test(NAME blast_gauge COMMAND ${PY} ${SRC}/test/check_blast.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/blast_free_air.opts ${CMAKE_BINARY_DIR}/test-output/blast_gauge 0.5)

# the same blast across the graded lattice (issue 15, item 3): a gauge in the uniform core and one past
# R0 (local spacing 1.18 dx) against the uniform lattice; the core's peak must agree to 1e-3 (measured
# 3e-7: nothing comes back from the seam), the outer one within the issue's 5 % (measured +0.04 % with the Shepard
# reading the check uses; the nearest particle's -5.65 % is which particle each lattice puts there: check_graded_blast.py)
# the gauges' nearest-particle reading reduces the smallest distance over ranks first: the reduced blast's
# gauges.csv (two gauges, 1072 readings) byte-identical on 1 and 3 ranks, besides the particle states
add_test(NAME ranks_blast_gauges COMMAND ${SRC}/test/check_ranks.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/blast_free_air.opts
         ${CMAKE_BINARY_DIR}/test-output/ranks_blast_gauges 1 3 -- -csph_dx 0.01875 -csph_gauges
         0.35355,0.35355,0.70711,0.70711 -csph_t_end 1.2e-3 -csph_domain 0,1.2,0,1.2 -csph_body1_box 0,1.2,0,1.2)
set_tests_properties(ranks_blast_gauges PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")

add_test(NAME graded_blast COMMAND ${PY} ${SRC}/test/check_graded_blast.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/blast_free_air.opts ${CMAKE_BINARY_DIR}/test-output/graded_blast 0.05)

# two tin droplets colliding head-on (issue 13), reduced (dx 50 um, to 3 us): the harmonic scheme
# keeps total z-momentum and energy to round-off over the run (measured 2e-16 and 6e-15 at 25 um
# over 10 us; bounds 1e-13 and 1e-12, round-off of a few thousand steps); parshikov2000 does not
# (its drift must exceed 1e-7: measured in scripts/droplets)
add_test(NAME droplets_conservation COMMAND ${PY} ${SRC}/test/check_conservation.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/tin_droplets.opts ${CMAKE_BINARY_DIR}/test-output/droplets 1e-13 1e-12 -csph_dx 5e-5 -csph_t_end 3e-6)
add_test(NAME droplets_parshikov2000_drifts COMMAND ${PY} ${SRC}/test/check_conservation.py $<TARGET_FILE:csph_exe>
         ${SRC}/cases/tin_droplets.opts ${CMAKE_BINARY_DIR}/test-output/droplets_p2000 1 1e-7 --expect-drift -csph_dx 5e-5
         -csph_t_end 3e-6 -csph_scheme parshikov2000)

# solids keep the parallel guarantees (issue 12): the Taylor bar (Johnson-Cook, a wall, the axis)
# at a coarse size is bit-identical on 1, 2 and 3 ranks and after a restart on 2 and 3 ranks
add_test(NAME ranks_taylor COMMAND ${SRC}/test/check_ranks.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/taylor_4340.opts
         ${CMAKE_BINARY_DIR}/test-output/ranks_taylor 1 2 3 -- -csph_dx 5e-4 -csph_t_end 4e-6)
add_test(NAME restart_taylor COMMAND ${SRC}/test/check_restart.sh $<TARGET_FILE:csph_exe> ${SRC}/cases/taylor_4340.opts
         ${CMAKE_BINARY_DIR}/test-output/restart_taylor 4e-6 0 -csph_dx 5e-4)
set_tests_properties(ranks_taylor restart_taylor PROPERTIES ENVIRONMENT "${MPIRUN_ENV}")

# thin-plate perforation (issue 13), reduced (dx 0.2 mm, H = 3.28 mm, to 8 us): the ball's velocity
# drop between eq. 18 (the plug rho S H taking U/2) and twice it (the plug carried at the ball's
# speed): measured 1.52 times eq. 18 at 0.2 mm, 1.30 at 0.1 mm; stable at 3.46 km/s with the total
# energy kept to 1e-12 (measured 2e-15)
add_test(NAME perforation_dU COMMAND ${PY} ${SRC}/scripts/perforation --exe $<TARGET_FILE:csph_exe> --H 3.28e-3 --dx 2e-4
         --no-picture --check 1.0,2.0 --out ${CMAKE_BINARY_DIR}/test-output/perforation)
