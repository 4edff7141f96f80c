# The C-sim shim of the Vitis HLS types offers only what ap_int.h / ap_axi_sdata.h have: the kernels' way of
# writing ranges, bits and side channels compiles, and members the shim once had and the vendor headers lack do not.
add_test(NAME hls_compat_vendor_members
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/hls_compat/vendor_members.cc)
set_tests_properties(hls_compat_vendor_members PROPERTIES LABELS unit)
foreach(case set_range set_bit kMask)
  string(REPLACE "kMask" "k_mask" file ${case})
  add_test(NAME hls_compat_refuses_${case}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DFILE=${CMAKE_CURRENT_SOURCE_DIR}/hls_compat/${file}.cc -DNAME=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/hls_compat/expect_compile_error.cmake)
  set_tests_properties(hls_compat_refuses_${case} PROPERTIES LABELS unit)
endforeach()
