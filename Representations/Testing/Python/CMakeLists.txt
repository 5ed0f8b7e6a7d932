# Tests of the render-view representation (RefractiveScattering::Representations):
# in pvpython and in the ParaView GUI, both rendering under Xvfb
# (RS_XVFB_RUN_TEST, cmake/rsTestPrograms.cmake).

# Screenshots against the filter's own view pass, interaction, lights, tiles.
if (RS_PVPYTHON_EXECUTABLE AND RS_XVFB_RUN)
  add_test(NAME RefractiveScattering-Python-Representation
    COMMAND "${RS_XVFB_RUN_TEST}" "${RS_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestRepresentation.py"
      "$<TARGET_FILE:RefractiveScattering>")
  set_tests_properties(RefractiveScattering-Python-Representation PROPERTIES
    ENVIRONMENT "${RS_TEST_PYTHON_ENVIRONMENT}"
    TIMEOUT 300
    PASS_REGULAR_EXPRESSION "representation: OK"
    FAIL_REGULAR_EXPRESSION "Segmentation|AddressSanitizer|Traceback|FAILED")
else ()
  message(STATUS "pvpython or xvfb-run not found: RefractiveScattering-Python-Representation is not added.")
endif ()

# The representation in the GUI's render view against the filter's own view pass.
if (RS_XVFB_RUN AND RS_PARAVIEW_GUI)
  add_test(NAME RefractiveScattering-GUI-Representation
    COMMAND "${RS_XVFB_RUN_TEST}" "${RS_PARAVIEW_GUI}"
      "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestRepresentationGUI.py" --exit)
  set_tests_properties(RefractiveScattering-GUI-Representation PROPERTIES
    ENVIRONMENT "RS_PLUGIN=$<TARGET_FILE:RefractiveScattering>;${RS_TEST_PYTHON_ENVIRONMENT};RS_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/GUI"
    PASS_REGULAR_EXPRESSION "GUI-REPRESENTATION-OK"
    FAIL_REGULAR_EXPRESSION "FAILED|Traceback"
    TIMEOUT 300)
else ()
  message(STATUS "xvfb-run or paraview not found: RefractiveScattering-GUI-Representation is not added (scripts/install-deps.sh installs both).")
endif ()
