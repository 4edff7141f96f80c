# libFuzzer targets, one per parser covis writes itself (docs/benchmarks.md, "Fuzzing"). Built only in a clang
# build with COVIS_FUZZ=ON (scripts/fuzz); the top CMakeLists adds this folder then. Each target compiles the
# parser's own source files (the rest of its module is not needed to call the parser) and links the covis
# libraries those use; every covis file is compiled with the coverage instrumentation and ASan + UBSan.
#
# Tests: fuzz_smoke_<target> runs 30 s (labels unit, fuzz: in the default suite), fuzz_long_<target> runs 600 s
# (labels slow, fuzz). Both start from the seeds make_seeds.py writes from the real data (fixture fuzz_seeds) and
# keep the inputs they find in the build folder (fuzz/corpus/<target>); a crash leaves its input in
# fuzz/artifacts/ and fails the test.

set(COVIS_FUZZ_SMOKE_SECONDS 120 CACHE STRING "Upper bound of each fuzz_smoke_* run (seconds)")
# The smoke run's length in inputs: with the fixed seed every machine runs the same inputs (1.5-94 s each on the 2-core VM).
set(COVIS_FUZZ_SMOKE_RUNS 60000 CACHE STRING "Inputs of each fuzz_smoke_* run")
set(COVIS_FUZZ_LONG_SECONDS 600 CACHE STRING "Length of each fuzz_long_* run (seconds)")
set(_fuzz_dir ${CMAKE_CURRENT_BINARY_DIR})
add_custom_target(covis_fuzz_targets)

# covis_add_fuzz_target(<name> SOURCES <covis sources...> LIBS <libs...>): builds fuzz_<name> from fuzz_<name>.cc.
function(covis_add_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cc ${F_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${F_LIBS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  covis_target_defaults(${target})
  add_dependencies(covis_fuzz_targets ${target})

  # -rss_limit_mb: a parser that allocates without bound is a finding; -timeout: one input taking seconds is a hang.
  set(run $<TARGET_FILE:${target}> -rss_limit_mb=2048 -timeout=10 -max_len=16384 -print_final_stats=1
          -artifact_prefix=${_fuzz_dir}/artifacts/${name}- ${_fuzz_dir}/corpus/${name} ${_fuzz_dir}/seeds/${name})
  # The smoke run is reproducible: a fixed seed, from the seeds alone into an emptied corpus of its own, so that the
  # default suite checks the same inputs on every machine (a fast one gets further along the same sequence). The
  # seeds go in as a list sorted by name (-seed_inputs): read from their folder, their order would be the file
  # system's, which differs between machines (libFuzzer's sort by size keeps it among seeds of one size).
  set(smoke_corpus ${_fuzz_dir}/smoke-corpus/${name})
  add_test(NAME fuzz_smoke_${name}
           COMMAND sh -c [=[corpus=$1 seeds=$2; shift 2; rm -rf "$corpus" && mkdir -p "$corpus" && find "$seeds" -type f | LC_ALL=C sort | paste -sd, - > "$corpus.seeds" && exec "$@" "-seed_inputs=@$corpus.seeds" "$corpus"]=]
                   fuzz_smoke ${smoke_corpus} ${_fuzz_dir}/seeds/${name}
                   $<TARGET_FILE:${target}> -seed=1 -rss_limit_mb=2048 -timeout=10 -max_len=16384 -print_final_stats=1
                   -artifact_prefix=${_fuzz_dir}/artifacts/${name}-
                   -runs=${COVIS_FUZZ_SMOKE_RUNS} -max_total_time=${COVIS_FUZZ_SMOKE_SECONDS})
  math(EXPR smoke_timeout "${COVIS_FUZZ_SMOKE_SECONDS} * 3 + 60")
  set_tests_properties(fuzz_smoke_${name} PROPERTIES LABELS "unit;fuzz" TIMEOUT ${smoke_timeout}
                       FIXTURES_REQUIRED fuzz_seeds)
  add_test(NAME fuzz_long_${name} COMMAND ${run} -max_total_time=${COVIS_FUZZ_LONG_SECONDS})
  math(EXPR long_timeout "${COVIS_FUZZ_LONG_SECONDS} + 300")
  set_tests_properties(fuzz_long_${name} PROPERTIES LABELS "slow;fuzz" TIMEOUT ${long_timeout}
                       FIXTURES_REQUIRED fuzz_seeds)
endfunction()

# The seeds, made from the data at test time (none of the data is kept in the repository); the working corpus
# and artifact folders must exist before libFuzzer starts.
add_test(NAME fuzz_seeds
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py --data ${COVIS_DATA_DIR}
                 --out ${_fuzz_dir}/seeds --corpus ${_fuzz_dir}/corpus --artifacts ${_fuzz_dir}/artifacts)
set_tests_properties(fuzz_seeds PROPERTIES LABELS "unit;slow;fuzz" FIXTURES_SETUP fuzz_seeds)

set(_sw ${PROJECT_SOURCE_DIR}/sw)
covis_add_fuzz_target(text_file LIBS covis_core)
covis_add_fuzz_target(image_header LIBS covis_core)
covis_add_fuzz_target(trajectory
  SOURCES ${_sw}/orb/orb_quality.cc ${_sw}/orb/orb_quality_stats.cc
  LIBS covis_eval)
covis_add_fuzz_target(calibration
  SOURCES ${_sw}/sfm/camera.cc ${_sw}/slam/rgbd_camera.cc ${_sw}/orb/orb_quality.cc ${_sw}/orb/orb_quality_stats.cc
  LIBS covis_core)
covis_add_fuzz_target(frame_lists
  SOURCES ${_sw}/slam/rgbd_list.cc ${_sw}/sfm/sequence.cc ${_sw}/sfm/camera.cc
  LIBS covis_eval)
covis_add_fuzz_target(features SOURCES ${_sw}/orb/orb_features_io.cc LIBS covis_core)
covis_add_fuzz_target(cloud SOURCES ${_sw}/recognize/cloud_io.cc LIBS covis_core pcl_common pcl_io)
covis_add_fuzz_target(cli_args LIBS covis_cli_args)
covis_add_fuzz_target(fast_records LIBS covis_fast_records)
covis_add_fuzz_target(orb_records
  SOURCES ${PROJECT_SOURCE_DIR}/drivers/orb/orb_records.cc
  LIBS covis_orb_level_regs covis_orb_patch_regs)
covis_add_fuzz_target(match_records LIBS covis_match_records)

# hw/util/regtool.py is Python: a seeded mutation fuzzer of its own (regtool_fuzz.py) on the real register
# descriptions, with the same two lengths.
set(_regtool_smoke_seconds 30)
set(_regtool_long_seconds ${COVIS_FUZZ_LONG_SECONDS})
foreach(_kind smoke long)
  add_test(NAME fuzz_${_kind}_regtool
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/regtool_fuzz.py --source ${PROJECT_SOURCE_DIR}
                   --seconds ${_regtool_${_kind}_seconds} --artifacts ${_fuzz_dir}/artifacts)
endforeach()
set_tests_properties(fuzz_smoke_regtool PROPERTIES LABELS "unit;fuzz" TIMEOUT 300)
set_tests_properties(fuzz_long_regtool PROPERTIES LABELS "slow;fuzz" TIMEOUT 1200)
