# cmake -DCXX=... -DSOURCE_DIR=... -DFILE=... -DNAME=... -P expect_compile_error.cmake
# Passes when FILE does not compile against the HLS shim and the compiler names NAME in its error (so the test
# fails when the shim offers NAME again, not when the file breaks for some other reason).
execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only -I${SOURCE_DIR} ${FILE}
                RESULT_VARIABLE result ERROR_VARIABLE errors OUTPUT_QUIET)
if(result EQUAL 0)
  message(FATAL_ERROR "${FILE} compiled against hls/common/hls_compat.h, which must not offer '${NAME}' (ap_int.h has no such member)")
endif()
string(FIND "${errors}" "${NAME}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${FILE} failed to compile, but not on '${NAME}':\n${errors}")
endif()
