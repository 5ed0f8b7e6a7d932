# The programs and paths that the Python and GUI tests share. Included by the
# top-level CMakeLists.txt before the plugin build, because vtk_module_build
# configures the modules' own Testing folders (Representations/Testing) there,
# before Testing/. A folder whose program is missing leaves its tests out and
# says so in a status message.
find_program(RS_PVPYTHON_EXECUTABLE NAMES pvpython HINTS /usr/bin
  DOC "pvpython used by the Python plugin tests")
find_program(RS_XVFB_RUN xvfb-run DOC "xvfb-run used by the tests that need an X display")
find_program(RS_PARAVIEW_GUI paraview DOC "the ParaView GUI used by the GUI tests")

# Runs a test command under its own Xvfb, retrying when the GL window cannot be
# created (see the script). Needs RS_XVFB_RUN.
set(RS_XVFB_RUN_TEST "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-test.sh")

# The folders of the Python modules that test scripts import from elsewhere,
# for the tests' ENVIRONMENT: rs_scenes.py (the example scenes) and the shared
# test helpers (rs_image_compare.py).
set(RS_TEST_PYTHON_ENVIRONMENT
  "RS_EXAMPLE_SCENES_DIR=${PROJECT_SOURCE_DIR}/Examples/pvpython"
  "RS_TEST_PYTHON_DIR=${PROJECT_SOURCE_DIR}/Testing/Python")
