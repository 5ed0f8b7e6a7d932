# Benchmarks print numbers; they are built, not run as tests.
add_executable(RefractiveScatteringBenchmark RefractiveScatteringBenchmark.cxx)
target_link_libraries(RefractiveScatteringBenchmark PRIVATE RefractiveScatteringDevice)
target_compile_options(RefractiveScatteringBenchmark PRIVATE ${rs_warning_flags})
