# GLM, as the target glm::glm (Debian's glmConfig.cmake may define only variables).
find_package(glm REQUIRED)
if (NOT TARGET glm::glm)
  add_library(glm::glm INTERFACE IMPORTED)
  set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GLM_INCLUDE_DIRS}")
endif ()
