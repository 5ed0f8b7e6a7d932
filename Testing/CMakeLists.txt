add_subdirectory(Cxx)
add_subdirectory(IO)
add_subdirectory(Python)
add_subdirectory(Benchmarks)

# The plugin in the real ParaView GUI, under Xvfb.
find_program(RS_XVFB_RUN xvfb-run)
find_program(RS_PARAVIEW_GUI paraview)
if (RS_XVFB_RUN AND RS_PARAVIEW_GUI)
  add_test(NAME RefractiveScattering-GUI
    COMMAND "${RS_XVFB_RUN}" -a "${RS_PARAVIEW_GUI}"
            "--script=${CMAKE_CURRENT_SOURCE_DIR}/GUI/TestRefractiveScatteringGUI.py" --exit)
  set_tests_properties(RefractiveScattering-GUI PROPERTIES
    ENVIRONMENT "RS_PLUGIN=$<TARGET_FILE:RefractiveScattering>"
    PASS_REGULAR_EXPRESSION "GUI-OK"
    TIMEOUT 300)
  # The representation in the GUI's render view against a baseline screenshot.
  add_test(NAME RefractiveScattering-GUI-Representation
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-test.sh" "${RS_PARAVIEW_GUI}"
            "--script=${CMAKE_CURRENT_SOURCE_DIR}/GUI/TestRepresentationGUI.py" --exit)
  set_tests_properties(RefractiveScattering-GUI-Representation PROPERTIES
    ENVIRONMENT "RS_PLUGIN=$<TARGET_FILE:RefractiveScattering>;RS_SOURCE_DIR=${PROJECT_SOURCE_DIR};RS_BASELINES=${PROJECT_SOURCE_DIR}/Testing/Baselines;RS_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/GUI"
    PASS_REGULAR_EXPRESSION "GUI-REPRESENTATION-OK"
    FAIL_REGULAR_EXPRESSION "FAILED|Traceback"
    TIMEOUT 300)
else ()
  message(STATUS "xvfb-run or paraview not found: the GUI tests are not added (scripts/install-deps.sh installs both).")
endif ()

# Formatting: the project's C++ follows VTK's clang-format style (.clang-format).
find_program(RS_CLANG_FORMAT NAMES clang-format clang-format-14)
if (RS_CLANG_FORMAT)
  file(GLOB_RECURSE rs_format_files
    "${PROJECT_SOURCE_DIR}/Adapters/*.h" "${PROJECT_SOURCE_DIR}/Adapters/*.cxx"
    "${PROJECT_SOURCE_DIR}/Core/*.h" "${PROJECT_SOURCE_DIR}/Core/*.cxx"
    "${PROJECT_SOURCE_DIR}/Device/*.h" "${PROJECT_SOURCE_DIR}/Device/*.cxx"
    "${PROJECT_SOURCE_DIR}/Filters/*.h" "${PROJECT_SOURCE_DIR}/Filters/*.cxx"
    "${PROJECT_SOURCE_DIR}/IO/*.h" "${PROJECT_SOURCE_DIR}/IO/*.cxx"
    "${PROJECT_SOURCE_DIR}/Reference/*.h" "${PROJECT_SOURCE_DIR}/Reference/*.cxx"
    "${PROJECT_SOURCE_DIR}/Representations/*.h" "${PROJECT_SOURCE_DIR}/Representations/*.cxx"
    "${PROJECT_SOURCE_DIR}/Testing/*.h" "${PROJECT_SOURCE_DIR}/Testing/*.cxx"
    "${PROJECT_SOURCE_DIR}/Examples/*.cxx")
  add_test(NAME RefractiveScattering-Format
    COMMAND "${RS_CLANG_FORMAT}" --dry-run -Werror ${rs_format_files})
endif ()

# Aborting a long execution mid-way (Documentation/hardening.md).
add_subdirectory(Abort)
