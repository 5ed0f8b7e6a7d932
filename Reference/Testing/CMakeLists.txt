# Tests of the reference renderer and of our renderer against it (no VTK):
# one driver, as VTK's create_test_sourcelist style. The test names keep the
# RefractiveScatteringCore- prefix that scripts and documents cite. Without
# RS_VALIDATION_TESTS only the reference renderer's quick checks are built.
set(reference_quick_tests
  TestReferenceBeerLambert.cxx
  TestReferenceRayPath.cxx
  TestReferenceSky.cxx)
set(reference_validation_tests
  TestReferenceEnergy.cxx
  TestReferenceModes.cxx
  TestReferenceSingleScattering.cxx)
set(reference_tests ${reference_quick_tests})
if (RS_VALIDATION_TESTS)
  list(APPEND reference_tests ${reference_validation_tests}
    TestValidationView.cxx
    TestValidationFluence.cxx
    TestValidationConvergence.cxx
    TestValidationBlocked.cxx
    TestValidationFloor.cxx
    TestValidationEscape.cxx
    RenderReferenceTruth.cxx
    TestReferenceMitsuba.cxx
    TestReferenceTruth.cxx)
endif ()
create_test_sourcelist(reference_test_sources RefractiveScatteringReferenceTests.cxx
  ${reference_tests})
add_executable(RefractiveScatteringReferenceTests ${reference_test_sources}
  rsReferenceTestUtilities.h rsValidationScenes.h)
# The validation tests run our renderer (rs::LightTransport) too, and the
# lattice alone through the device's testing interface.
target_link_libraries(RefractiveScatteringReferenceTests PRIVATE RefractiveScatteringReference
  RefractiveScatteringDeviceTesting)
target_compile_options(RefractiveScatteringReferenceTests PRIVATE ${rs_warning_flags})
# The scenes and the Mitsuba truth (Reference/Testing/Validation) the renderers are compared with.
target_compile_definitions(RefractiveScatteringReferenceTests PRIVATE
  RS_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Validation")
foreach (test IN LISTS reference_quick_tests reference_validation_tests)
  if (NOT RS_VALIDATION_TESTS AND NOT test IN_LIST reference_quick_tests)
    continue ()
  endif ()
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME RefractiveScatteringCore-${name}
    COMMAND RefractiveScatteringReferenceTests ${name})
endforeach ()
if (NOT RS_VALIDATION_TESTS)
  return ()
endif ()

# One test per validation scene and method: scene:samples per pixel:method (64 x 64 images;
# PathTracing everywhere, FluenceMarching on the scenes that exercise its photon emitters).
foreach (case IN ITEMS slab:256:PathTracing sphere_a0500:512:PathTracing
                       sphere_a0950:512:PathTracing sphere_a0999:512:PathTracing
                       two_spheres:512:PathTracing cloud_spot:1024:PathTracing
                       thin_point:1024:PathTracing sphere_spot:1024:PathTracing
                       sphere_a0500:16:FluenceMarching
                       cloud_spot:16:FluenceMarching thin_point:16:FluenceMarching)
  string(REPLACE ":" ";" fields "${case}")
  list(GET fields 0 scene)
  list(GET fields 1 spp)
  list(GET fields 2 method)
  set(name RefractiveScatteringCore-TestReferenceMitsuba-${scene}-${method})
  add_test(NAME ${name}
    COMMAND RefractiveScatteringReferenceTests TestReferenceMitsuba ${scene} ${spp} ${method})
  set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR: ")
endforeach ()

# The refracting scenes against the reference renderer's own committed truth:
# scene:samples per pixel:photons per light.
foreach (case IN ITEMS luneburg_lens:4:524288 graded_sphere:4:524288)
  string(REPLACE ":" ";" fields "${case}")
  list(GET fields 0 scene)
  list(GET fields 1 spp)
  list(GET fields 2 photons)
  add_test(NAME RefractiveScatteringCore-TestReferenceTruth-${scene}
    COMMAND RefractiveScatteringReferenceTests TestReferenceTruth ${scene} ${spp} ${photons})
  set_tests_properties(RefractiveScatteringCore-TestReferenceTruth-${scene} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ")
endforeach ()

# Our renderer (light pass, lattice, view pass) against the truth of each
# validation scene: scene:samples per pixel:relative RMSE limit:energy limit.
# Limits: the measured value (Documentation/validation.md) plus a margin of
# about a third, within the validation targets (0.10 and 0.05). sphere_spot_n13's
# limits follow its measured 0.0510 / 1.0062 (vacuum faces at transport's length
# with total internal reflection): RMSE plus about a third, energy deviation plus
# four standard deviations of the image energy (about 0.3% at 16 spp), rounded
# up. sphere_spot is the
# paper's Fig. 7; sphere_spot_n13 is the same sphere with n = 1.3 inside.
# The index-matched scenes (slab to thin_point, sphere_spot) assert at most the
# physics issue's accuracy targets against Mitsuba 3: relative RMSE <= 0.05 and
# energy within 0.02 (measured: Documentation/validation.md).
# The sky-lit refracting scenes (*_sky) assert the physics issue's accuracy
# targets against their independent truth (SkyTracing): relative RMSE <= 0.08
# and energy within 0.03, on the medium's pixels.
foreach (case IN ITEMS slab:16:0.01:0.005 sphere_a0500:16:0.045:0.02 sphere_a0950:16:0.05:0.02
                       sphere_a0999:16:0.05:0.02 two_spheres:16:0.05:0.02
                       cloud_spot:16:0.035:0.01 thin_point:16:0.02:0.01
                       luneburg_lens:16:0.10:0.04 graded_sphere:16:0.075:0.05
                       sphere_spot:16:0.05:0.02 sphere_spot_n13:16:0.07:0.02
                       luneburg_lens_sky:64:0.08:0.03 graded_sphere_sky:64:0.08:0.03
                       sphere_n13_sky:64:0.08:0.03)
  # ours
  string(REPLACE ":" ";" fields "${case}")
  list(GET fields 0 scene)
  list(GET fields 1 spp)
  list(GET fields 2 rmse)
  list(GET fields 3 energy)
  add_test(NAME RefractiveScatteringCore-TestValidationView-${scene}
    COMMAND RefractiveScatteringReferenceTests TestValidationView ${scene} ${spp} ${rmse} ${energy})
  set_tests_properties(RefractiveScatteringCore-TestValidationView-${scene} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ")
endforeach ()

# Our fluence rate against the reference renderer's photon fluence:
# scene:photons per light:radius:absorbed-power limit:core-fluence limit:shell-fluence limit,
# limits the measured deviation plus about a third (Documentation/validation.md;
# the reference's photon noise on these sums is about 1% at 2^18 photons). The
# shell limits: the measured deviation (1.0010, 1.0090, 1.0267) plus four noise
# standard deviations of the shell mean, 1% x sqrt(2^18 / photons), rounded up.
# sphere_a0950's limits follow the Milne-consistent vacuum rule, which raised its
# absorbed / core / shell ratios from 1.0055 / 1.0385 / 1.0024 to 1.0223 / 1.0450 /
# 1.0202 while its image came within 0.1% of Mitsuba's energy: the measured
# deviation plus four noise standard deviations (0.25% each at 2^22 photons).
foreach (case IN ITEMS sphere_a0950:4194304:0.7:0.033:0.055:0.031
                       luneburg_lens:1048576:0.75:0.03:0.10:0.03
                       graded_sphere:1048576:0.7:0.075:0.17:0.05)
  string(REPLACE ":" ";" fields "${case}")
  list(GET fields 0 scene)
  list(GET fields 1 photons)
  list(GET fields 2 radius)
  list(GET fields 3 absorbed)
  list(GET fields 4 core)
  list(GET fields 5 shell)
  add_test(NAME RefractiveScatteringCore-TestValidationFluence-${scene}
    COMMAND RefractiveScatteringReferenceTests TestValidationFluence ${scene} ${photons} ${radius}
            ${absorbed} ${core} ${shell})
  set_tests_properties(RefractiveScatteringCore-TestValidationFluence-${scene} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ")
endforeach ()

# An index step (n = 1 above, 1.5 below) inside a scattering cube, against the
# reference renderer's photons: the step's own error (each half's ratio over
# that of the same cube without the step, index_step_control) within the
# physics target of 3%; each half's ratio is printed against the same target.
# Absorbed, core and shell: regression limits, the measured 1.1265, 1.0653,
# 1.0749 (the cube's own excess, which grows with depth; the same in the
# control) plus four photon-noise standard deviations (about 0.7% each at 2^19).
add_test(NAME RefractiveScatteringCore-TestValidationFluence-index_step
  COMMAND RefractiveScatteringReferenceTests TestValidationFluence index_step 524288 0.6
          0.16 0.10 0.11 0.03 index_step_control)
set_tests_properties(RefractiveScatteringCore-TestValidationFluence-index_step PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERROR: ")

# Convergence studies (error against grid size, StepSize, ConvergenceThreshold), the CI
# subsets; the full sweeps for Documentation/validation.md are
# Reference/Testing/Validation/make_convergence_plots.py --run BUILD_DIR (not tests).
foreach (study IN ITEMS resolution stepsize threshold)
  add_test(NAME RefractiveScatteringCore-TestValidationConvergence-${study}
    COMMAND RefractiveScatteringReferenceTests TestValidationConvergence ${study})
  set_tests_properties(RefractiveScatteringCore-TestValidationConvergence-${study} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ")
endforeach ()

# The paper's Fig. 6: blocked against global lattice through the whole renderer
# (Reference/Testing/TestValidationBlocked.cxx): scene:samples per pixel:converged
# relative RMSE limit:converged energy limit:fixed step counts. Converged limits:
# each run stops with an estimated remaining fluence under 1e-4 of its total and
# both tend to the same fluence, so 2e-4 (measured: below 1e-5).
foreach (case IN ITEMS sphere_a0500:16:2e-4:2e-4:16,32,64 sphere_a0999:16:2e-4:2e-4:32,128)
  # Fig. 6
  string(REPLACE ":" ";" fields "${case}")
  list(GET fields 0 scene)
  list(GET fields 1 spp)
  list(GET fields 2 rmse)
  list(GET fields 3 energy)
  list(GET fields 4 steps)
  string(REPLACE "," ";" steps "${steps}")
  add_test(NAME RefractiveScatteringCore-TestValidationBlocked-${scene}
    COMMAND RefractiveScatteringReferenceTests TestValidationBlocked ${scene} ${spp} ${rmse} ${energy}
            ${steps})
  set_tests_properties(RefractiveScatteringCore-TestValidationBlocked-${scene} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: ")
endforeach ()

# The ground plane against the reference renderer's floor and a closed form
# (Reference/Testing/TestValidationFloor.cxx).
foreach (case IN ITEMS absorber cut stand sparse)
  add_test(NAME RefractiveScatteringCore-TestValidationFloor-${case}
    COMMAND RefractiveScatteringReferenceTests TestValidationFloor ${case})
endforeach ()

# Diffuse light carried across vacuum to another object and to the floor,
# against the reference renderer (Reference/Testing/TestValidationEscape.cxx).
foreach (case IN ITEMS gap floor)
  add_test(NAME RefractiveScatteringCore-TestValidationEscape-${case}
    COMMAND RefractiveScatteringReferenceTests TestValidationEscape ${case})
endforeach ()
