# Test oracles: the reference renderer (an independent CPU Monte Carlo of the
# same physics: Beer-Lambert tallies, photon fluence and curved camera rays)
# and closed-form results (rsAnalytic.h). Pure C++ on top of the core, linked
# only by tests, never into the plugin.
add_library(RefractiveScatteringReference STATIC
  rsAnalytic.h
  rsReferenceRenderer.cxx
  rsReferenceRenderer.h)
target_include_directories(RefractiveScatteringReference PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RefractiveScatteringReference PUBLIC RefractiveScatteringCore)
target_compile_options(RefractiveScatteringReference PRIVATE ${rs_warning_flags})

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
