# The tests of the plugin as a whole (pvpython, GUI, traces); the tests of each
# VTK module are in its own Testing folder (Filters/, IO/, Representations/).
add_subdirectory(Python)
add_subdirectory(Benchmarks)

# The device bundle (scripts/device-check.sh): the VTK-free layers built
# without ParaView, packed with the ICD loader, then run from the bundle on
# PoCL (its quick tests and the benchmark at 32^3), as on a GPU node.
find_program(RS_BASH bash)
if (RS_BASH)
  add_test(NAME RefractiveScattering-DeviceBundle
    COMMAND "${RS_BASH}" "${PROJECT_SOURCE_DIR}/scripts/device-check.sh" --local
      --bundle "${CMAKE_CURRENT_BINARY_DIR}/device-bundle")
  set_tests_properties(RefractiveScattering-DeviceBundle PROPERTIES
    TIMEOUT 900
    PASS_REGULAR_EXPRESSION "tests: [0-9]+ passed, 0 failed"
    FAIL_REGULAR_EXPRESSION "ERROR")
endif ()

# The plugin in the real ParaView GUI, under Xvfb (RS_XVFB_RUN, RS_PARAVIEW_GUI:
# cmake/rsTestPrograms.cmake).
if (RS_XVFB_RUN AND RS_PARAVIEW_GUI)
  add_test(NAME RefractiveScattering-GUI
    COMMAND "${RS_XVFB_RUN}" -a "${RS_PARAVIEW_GUI}"
            "--script=${CMAKE_CURRENT_SOURCE_DIR}/GUI/TestRefractiveScatteringGUI.py" --exit)
  set_tests_properties(RefractiveScattering-GUI PROPERTIES
    ENVIRONMENT "RS_PLUGIN=$<TARGET_FILE:RefractiveScattering>"
    PASS_REGULAR_EXPRESSION "GUI-OK"
    TIMEOUT 300)
else ()
  message(STATUS "xvfb-run or paraview not found: RefractiveScattering-GUI is not added (scripts/install-deps.sh installs both).")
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
