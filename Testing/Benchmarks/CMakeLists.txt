# Benchmarks print numbers; they are built, not run as tests.
add_executable(RefractiveScatteringBenchmark RefractiveScatteringBenchmark.cxx)
target_link_libraries(RefractiveScatteringBenchmark PRIVATE RefractiveScatteringCore)
target_compile_options(RefractiveScatteringBenchmark PRIVATE ${rs_warning_flags})
