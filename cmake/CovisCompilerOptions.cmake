# Warnings and the sanitizer build shared by every covis target.
option(COVIS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COVIS_WERROR "Treat compiler warnings as errors" OFF)

add_library(covis_compile_options INTERFACE)
target_compile_options(covis_compile_options INTERFACE -Wall -Wextra)
if(COVIS_WERROR)
  target_compile_options(covis_compile_options INTERFACE -Werror)
endif()

if(COVIS_SANITIZE)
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
endif()

# covis_target_defaults(target): warnings on for code we own (not for generated Verilator sources).
function(covis_target_defaults target)
  target_link_libraries(${target} PRIVATE covis_compile_options)
endfunction()
