cmake_minimum_required(VERSION 3.16)
project(RefractiveScattering VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(BUILD_TESTING "Build the tests" ON)
option(RS_WARNINGS_AS_ERRORS "Treat warnings in the project's own code as errors" ON)
option(RS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The sanitized CI pass does not run the validation tests (cmake/rsTestLabels.cmake):
# it need not build them either.
option(RS_VALIDATION_TESTS "Build the validation tests (comparisons with the reference renderer and Mitsuba)" ON)
# The device bundle (scripts/device-check.sh): the layers without VTK (Core,
# Device, Reference), their tests and the device benchmark, for machines
# without ParaView (GPU compute nodes).
option(RS_CORE_ONLY "Build only the VTK-free layers, their tests and the device benchmark (no ParaView)" OFF)

# Sanitizers (Documentation/hardening.md): every target of this project
# (core, kernels library, VTK module, plugin and its wrapping, tests, examples)
# is compiled and linked with ASan + UBSan; UBSan findings abort. ParaView,
# Python and PoCL are not instrumented; processes that load the plugin into an
# uninstrumented executable (pvpython, paraview) need the ASan runtime
# preloaded (scripts/run-sanitized-tests.sh shows how).
if (RS_SANITIZE)
  set(rs_sanitize_flags
    "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
  string(APPEND CMAKE_C_FLAGS " ${rs_sanitize_flags}")
  string(APPEND CMAKE_CXX_FLAGS " ${rs_sanitize_flags}")
  string(APPEND CMAKE_EXE_LINKER_FLAGS " ${rs_sanitize_flags}")
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " ${rs_sanitize_flags}")
  string(APPEND CMAKE_MODULE_LINKER_FLAGS " ${rs_sanitize_flags}")
endif ()

if (NOT RS_CORE_ONLY)
  find_package(ParaView 5.11 REQUIRED
    COMPONENTS RemotingCore RemotingServerManager RemotingViews VTKExtensionsCore)
endif ()
find_package(OpenCL REQUIRED)
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/rsFindGLM.cmake")
if (NOT RS_CORE_ONLY)
  include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/rsFindOpenVDB.cmake")
endif ()

include(CTest)
enable_testing()

# Warning flags for the project's own targets (not for generated wrapping code).
set(rs_warning_flags -Wall -Wextra)
if (RS_WARNINGS_AS_ERRORS)
  list(APPEND rs_warning_flags -Werror)
endif ()

# The pure C++ core (no VTK, no OpenCL) and the device layer (OpenCL host
# code and kernels, no VTK).
add_subdirectory(Core)
add_subdirectory(Device)
# Test oracles (reference renderer, closed forms), linked only by tests.
add_subdirectory(Reference)

if (RS_CORE_ONLY)
  add_subdirectory(Testing/Benchmarks)
  include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/rsTestLabels.cmake")
  return ()
endif ()

# The programs and paths the Python and GUI tests use, found before the plugin
# build configures the modules' Testing folders.
if (BUILD_TESTING)
  include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/rsTestPrograms.cmake")
endif ()

# The ParaView plugin with its VTK modules (Adapters/, Filters/, IO/,
# Representations/); vtk_module_build adds each module's Testing folder.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

foreach (module IN ITEMS VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  if (NOT TARGET "${module}")
    message(FATAL_ERROR "Missing required module: ${module}")
  endif ()
endforeach ()

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS ${plugins}
  AUTOLOAD ${plugins})

add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

# ctest labels by test name (quick, validation, python, gui), for every directory above.
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/rsTestLabels.cmake")
