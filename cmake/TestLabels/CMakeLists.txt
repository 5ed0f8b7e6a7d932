# Applies the labels that cmake/rsTestLabels.cmake computed (see there).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${PROJECT_BINARY_DIR}/rsTestLabels-ctest.cmake")
