find_package(benchmark REQUIRED)
# covis_add_benchmark(<name> SOURCES <files...> LIBS <libs...>)
function(covis_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} covis_test_support benchmark::benchmark)
  covis_target_defaults(${name})
endfunction()

# Each module registers its benchmarks in tests/bench/<module>.cmake.
covis_include_module_files()
