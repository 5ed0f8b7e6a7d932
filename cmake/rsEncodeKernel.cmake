# Embeds an OpenCL source file as a C++ string at build time.
#
#   rs_encode_kernel(INPUT <file.cl> NAME <name> SOURCE_OUTPUT <var> HEADER_OUTPUT <var>)
#
# Generates <name>.h declaring `extern const char* const <name>;` and
# <name>.cxx defining it from the file's content, so the .cl file stays plain,
# standalone OpenCL. Unlike vtk_encode_string, the output includes no VTK
# header, which keeps the core free of VTK.
set(_rs_encode_kernel_script "${CMAKE_CURRENT_LIST_FILE}")

function (rs_encode_kernel)
  cmake_parse_arguments(PARSE_ARGV 0 _rs "" "INPUT;NAME;SOURCE_OUTPUT;HEADER_OUTPUT" "")
  get_filename_component(_input "${_rs_INPUT}" ABSOLUTE)
  set(_header "${CMAKE_CURRENT_BINARY_DIR}/${_rs_NAME}.h")
  set(_source "${CMAKE_CURRENT_BINARY_DIR}/${_rs_NAME}.cxx")
  add_custom_command(
    OUTPUT "${_header}" "${_source}"
    DEPENDS "${_input}" "${_rs_encode_kernel_script}"
    COMMAND "${CMAKE_COMMAND}" "-Dinput=${_input}" "-Dname=${_rs_NAME}"
            "-Dheader=${_header}" "-Dsource=${_source}" -P "${_rs_encode_kernel_script}"
    COMMENT "Embedding OpenCL kernel ${_rs_INPUT}")
  set("${_rs_SOURCE_OUTPUT}" "${_source}" PARENT_SCOPE)
  set("${_rs_HEADER_OUTPUT}" "${_header}" PARENT_SCOPE)
endfunction ()

if (CMAKE_SCRIPT_MODE_FILE AND DEFINED input)
  file(READ "${input}" _content)
  string(FIND "${_content}" ")rs_cl\"" _clash)
  if (NOT _clash EQUAL -1)
    message(FATAL_ERROR "${input} contains the raw-string delimiter )rs_cl\"")
  endif ()
  file(WRITE "${header}"
    "// Generated from ${input}; do not edit.\n"
    "#ifndef ${name}_h\n#define ${name}_h\n"
    "extern const char* const ${name};\n#endif\n")
  # Split into chunks below the 64 KiB string-literal limit of some compilers.
  string(LENGTH "${_content}" _len)
  set(_out "// Generated from ${input}; do not edit.\n#include \"${name}.h\"\n")
  string(APPEND _out "const char* const ${name} =\n")
  set(_pos 0)
  while (_pos LESS _len)
    string(SUBSTRING "${_content}" ${_pos} 16000 _chunk)
    string(APPEND _out "R\"rs_cl(${_chunk})rs_cl\"\n")
    math(EXPR _pos "${_pos} + 16000")
  endwhile ()
  string(APPEND _out ";\n")
  file(WRITE "${source}" "${_out}")
endif ()
