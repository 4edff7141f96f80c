# Register tooling. covis_regtool(<kernel> <json>) runs hw/util/regtool.py on the IP's register description at
# configure time (and again whenever the description or the tool changes) and provides:
#   - INTERFACE target covis_<kernel>_regs: include dir with ${COVIS_GENERATED_DIR}/regs/<kernel>_regs.h
#     (#include "regs/<kernel>_regs.h")
#   - COVIS_<KERNEL>_REG_TOP_SV (cache, internal): path of the generated <kernel>_reg_top.sv for verilate()
#   - test regtool_<kernel>_doc (label unit): fails when docs/kernels/<kernel>.md has a stale register table
set(COVIS_REGTOOL ${CMAKE_CURRENT_SOURCE_DIR}/regtool.py CACHE INTERNAL "register generator")

function(covis_regtool kernel json)
  get_filename_component(json ${json} ABSOLUTE)
  set(out_rtl ${COVIS_GENERATED_DIR}/rtl)
  set(out_regs ${COVIS_GENERATED_DIR}/regs)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${json} ${COVIS_REGTOOL})
  execute_process(
    COMMAND ${Python3_EXECUTABLE} ${COVIS_REGTOOL} ${json} --sv-out ${out_rtl} --header-out ${out_regs}
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "covis_regtool(${kernel}): ${err}")
  endif()
  add_library(covis_${kernel}_regs INTERFACE)
  target_include_directories(covis_${kernel}_regs INTERFACE ${COVIS_GENERATED_DIR})
  string(TOUPPER ${kernel} upper)
  set(COVIS_${upper}_REG_TOP_SV ${out_rtl}/${kernel}_reg_top.sv CACHE INTERNAL "generated register block of ${kernel}")
  set(doc ${PROJECT_SOURCE_DIR}/docs/kernels/${kernel}.md)
  if(COVIS_BUILD_TESTS)
    add_test(NAME regtool_${kernel}_doc
             COMMAND ${Python3_EXECUTABLE} ${COVIS_REGTOOL} ${json} --doc ${doc} --check)
    set_tests_properties(regtool_${kernel}_doc PROPERTIES LABELS unit)
  endif()
endfunction()
