# GLM, as the target glm::glm (Debian's glmConfig.cmake may define only
# variables; where there is no config, as in the device bundle's sources, the
# headers found in GLM_INCLUDE_DIRS or on the include path).
find_package(glm QUIET)
if (NOT glm_FOUND)
  find_path(GLM_INCLUDE_DIRS NAMES glm/glm.hpp)
  if (NOT GLM_INCLUDE_DIRS)
    message(FATAL_ERROR "GLM not found: install libglm-dev (scripts/install-deps.sh) or set GLM_INCLUDE_DIRS")
  endif ()
endif ()
if (NOT TARGET glm::glm)
  add_library(glm::glm INTERFACE IMPORTED)
  set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GLM_INCLUDE_DIRS}")
endif ()
