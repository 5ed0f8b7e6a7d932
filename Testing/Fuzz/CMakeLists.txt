# libFuzzer harnesses (Documentation/hardening.md). A project of its own, built
# with clang (-fsanitize=fuzzer,address,undefined) by scripts/build-fuzzers.sh:
#   cmake -S Testing/Fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
# The core's sources (no OpenCL) are compiled into the fuzzer with the same
# instrumentation (the main build uses g++, whose sanitizer runtime cannot be
# mixed with clang's); the core itself is not changed.
cmake_minimum_required(VERSION 3.16)
project(RefractiveScatteringFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif ()
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif ()

get_filename_component(rs_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
include("${rs_root}/cmake/rsFindGLM.cmake")

set(rs_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
file(GLOB rs_core_sources CONFIGURE_DEPENDS "${rs_root}/Core/*.cxx")

add_executable(FuzzMaterialValidation FuzzMaterialValidation.cxx ${rs_core_sources})
target_include_directories(FuzzMaterialValidation PRIVATE "${rs_root}/Core")
target_link_libraries(FuzzMaterialValidation PRIVATE glm::glm)
target_compile_options(FuzzMaterialValidation PRIVATE ${rs_fuzz_flags} -Wall -Wextra)
target_link_options(FuzzMaterialValidation PRIVATE ${rs_fuzz_flags})

# The OpenVDB reader's core (IO/rsOpenVDB*.cxx) against Debian's libopenvdb
# (not instrumented; it links against libstdc++ like clang's default).
include("${rs_root}/cmake/rsFindOpenVDB.cmake")
add_executable(FuzzOpenVDBReader FuzzOpenVDBReader.cxx "${rs_root}/IO/rsOpenVDBFile.cxx"
  "${rs_root}/IO/rsOpenVDBSampling.cxx" "${rs_root}/IO/rsOpenVDBScan.cxx")
target_include_directories(FuzzOpenVDBReader PRIVATE "${rs_root}/IO")
target_link_libraries(FuzzOpenVDBReader PRIVATE OpenVDB::openvdb)
# -fno-sanitize=alignment: oneTBB's concurrent_hash_map (used by OpenVDB's
# value accessors, header code compiled here) downcasts its sentinel pointer
# value 3, which UBSan's alignment check reports on every valid file.
target_compile_options(FuzzOpenVDBReader PRIVATE ${rs_fuzz_flags} -fno-sanitize=alignment
  -Wall -Wextra)
target_link_options(FuzzOpenVDBReader PRIVATE ${rs_fuzz_flags})
