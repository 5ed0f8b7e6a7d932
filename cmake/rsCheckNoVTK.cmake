# The include rules of the layers (ctest script mode, -DROOT=<source dir>):
#  - Core/ (the scene model) and Reference/ (the test oracles) include no
#    VTK, no OpenCL and no MPI header;
#  - Device/ (the OpenCL host code and kernels) includes no VTK header;
#  - nothing outside Device/ includes CL/opencl.hpp or CL/cl.h.
# Fails with the offending lines.
set(bad)
set(count 0)

# Appends to `bad` the lines of the files matching `globs` that include a
# header matching `regex` (a regular expression on the included name).
function (rs_check_includes what regex)
  set(files ${ARGN})
  foreach (f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "#[ \t]*include[ \t]*[<\"](${regex})")
    if (lines)
      file(RELATIVE_PATH rel "${ROOT}" "${f}")
      list(APPEND bad "${rel} (${what}): ${lines}")
    endif ()
  endforeach ()
  list(LENGTH files n)
  math(EXPR total "${count} + ${n}")
  set(count "${total}" PARENT_SCOPE)
  set(bad "${bad}" PARENT_SCOPE)
endfunction ()

set(rs_vtk "vtk")
set(rs_cl "CL/|cl\\.h|opencl\\.h")
set(rs_mpi "mpi\\.h|mpi/|mpi\\.hpp")

file(GLOB_RECURSE core_files "${ROOT}/Core/*.h" "${ROOT}/Core/*.cxx")
rs_check_includes("Core: no VTK, OpenCL or MPI" "${rs_vtk}|${rs_cl}|${rs_mpi}" ${core_files})

file(GLOB_RECURSE reference_files "${ROOT}/Reference/*.h" "${ROOT}/Reference/*.cxx")
rs_check_includes("Reference: no VTK, OpenCL or MPI" "${rs_vtk}|${rs_cl}|${rs_mpi}" ${reference_files})

file(GLOB_RECURSE device_files "${ROOT}/Device/*.h" "${ROOT}/Device/*.cxx" "${ROOT}/Device/*.cl")
rs_check_includes("Device: no VTK" "${rs_vtk}" ${device_files})

file(GLOB_RECURSE all_files "${ROOT}/*.h" "${ROOT}/*.cxx" "${ROOT}/*.hpp" "${ROOT}/*.cpp")
set(outside)
foreach (f IN LISTS all_files)
  file(RELATIVE_PATH rel "${ROOT}" "${f}")
  if (NOT rel MATCHES "^(Device/|build[^/]*/|out/|\\.)")
    list(APPEND outside "${f}")
  endif ()
endforeach ()
rs_check_includes("outside Device/: no OpenCL" "CL/opencl\\.hpp|CL/cl\\.h|CL/cl2\\.hpp" ${outside})

if (bad)
  string(REPLACE ";" "\n" bad "${bad}")
  message(FATAL_ERROR "Include rules broken:\n${bad}")
endif ()
message(STATUS "checked ${count} files: Core and Reference include no VTK, OpenCL or MPI header; Device no VTK; "
  "only Device/ includes the OpenCL headers")
