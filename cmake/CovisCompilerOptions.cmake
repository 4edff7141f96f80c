# Warnings and the sanitizer build shared by every covis target.
option(COVIS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COVIS_WERROR "Treat compiler warnings as errors" OFF)
# The libFuzzer targets of tests/fuzz: a build of its own, configured with clang (scripts/fuzz). Every covis library
# is then compiled with libFuzzer's coverage instrumentation and the sanitizers below, so the fuzzers see and check
# the parsers' own code, not only the harnesses.
option(COVIS_FUZZ "Build the libFuzzer targets (tests/fuzz); needs clang" OFF)
if(COVIS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "COVIS_FUZZ=ON needs clang (libFuzzer), but the C++ compiler is ${CMAKE_CXX_COMPILER_ID} "
                      "${CMAKE_CXX_COMPILER}; configure a separate build with CC=clang CXX=clang++ (scripts/fuzz)")
endif()

add_library(covis_compile_options INTERFACE)
target_compile_options(covis_compile_options INTERFACE -Wall -Wextra)
if(COVIS_WERROR)
  target_compile_options(covis_compile_options INTERFACE -Werror)
endif()

if(COVIS_SANITIZE OR COVIS_FUZZ)
  set(_covis_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_covis_san})
  add_link_options(-fsanitize=address,undefined)
  # Eigen 3.4 stops trusting glibc's 16-byte malloc alignment when it sees __SANITIZE_ADDRESS__ (Memory.h,
  # EIGEN_GLIBC_MALLOC_ALREADY_ALIGNED) and then over-allocates and offsets every aligned_allocator buffer. The
  # Debian libraries (PCL here) are built without ASan and free such buffers with plain free(), so a
  # pcl::Correspondences vector grown in our code and freed inside libpcl is a bad free (recognizer_test,
  # Hough3DGrouping). ASan's malloc returns 16-byte aligned blocks on x86-64 like glibc's (its chunks and redzones
  # are multiples of 16), so telling Eigen so gives our objects the same allocation ABI as the libraries. Only
  # code we own (covis_target_defaults) includes Eigen; the Verilated models do not.
  target_compile_definitions(covis_compile_options INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # Verilator's slow-path files (__Slow.cpp: constructors, eval_static/initial/settle, run at model construction and
  # the first eval) of the two matcher models each hold one ~100k-statement eval_initial that fills the 64-entry
  # count table of every match_c63 instance. GCC 12 instrumenting it for ASan+UBSan had not finished after 50 min
  # (Vpl_match_top ..._0__Slow.cpp, 15 MB; 111 s in the Release build, 6 min here with this flag; -O0 with the
  # sanitizers was still running after 8 min), so the sanitizer build never reached the twin suites. That cold code
  # is generated, not ours; the per-cycle eval code and all of our C++ stay instrumented.
  set(COVIS_VERILATOR_OPT_SLOW -fno-sanitize=all)
endif()
if(COVIS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link -g)
endif()

# A 32-bit glibc (armhf) aligns malloc to 8 bytes only, so Eigen hands out its 16-byte aligned objects from its own
# allocator (handmade_aligned_malloc: the block's start stored just before it) through the class operator new /
# delete of EIGEN_MAKE_ALIGNED_OPERATOR_NEW, but only before C++17: under C++17 the macro is empty and the
# language's aligned new takes over. Debian's PCL is compiled as C++14, covis as C++20, so a PCL object made in our
# code and deleted inside libpcl (or the reverse) went back to the other allocator ("double free or corruption" in
# every SHOT estimation on armhf). Eigen's pre-C++17 operators in our code make both sides one allocator. 64-bit
# glibc aligns to 16 and Eigen uses malloc there, which both sides agree on.
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
  target_compile_definitions(covis_compile_options INTERFACE EIGEN_HAS_CXX17_OVERALIGN=0)
endif()

# covis_target_defaults(target): warnings on for code we own (not for generated Verilator sources).
function(covis_target_defaults target)
  target_link_libraries(${target} PRIVATE covis_compile_options)
endfunction()
