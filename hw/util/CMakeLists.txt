# Register tooling. covis_regtool(<kernel> <json>) runs hw/util/regtool.py on the IP's register description at
# configure time (and again whenever the description or the tool changes) and provides:
#   - INTERFACE target covis_<kernel>_regs: include dir with ${COVIS_GENERATED_DIR}/regs/<kernel>_regs.h (drivers:
#     #include "regs/<kernel>_regs.h") and regs/<kernel>_consts.h (the C++14 constants the HLS kernels include)
#   - COVIS_<KERNEL>_REG_TOP_SV (cache, internal): path of the generated <kernel>_reg_top.sv (package
#     <kernel>_reg_pkg, then the register block) for verilate(); it comes first in every RTL source list
#   - test regtool_<kernel>_doc (label unit): fails when docs/kernels/<kernel>.md has a stale register table
set(COVIS_REGTOOL ${CMAKE_CURRENT_SOURCE_DIR}/regtool.py CACHE INTERNAL "register generator")

function(covis_regtool kernel json)
  get_filename_component(json ${json} ABSOLUTE)
  set(out_rtl ${COVIS_GENERATED_DIR}/rtl)
  set(out_regs ${COVIS_GENERATED_DIR}/regs)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${json} ${COVIS_REGTOOL}
                                                                 ${PROJECT_SOURCE_DIR}/hw/util/desc_json.py)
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

# covis_rtl_checks(<name> TOP <module> SOURCES <files...> [WAIVERS <vlt...>] [VERILATOR_ARGS <args...>] [YOSYS])
# The two seconds-long checks every RTL IP gets (label unit):
#   <name>_lint         Verilator -Wall lint of the sources (waivers only from WAIVERS);
#   <name>_yosys_parse  with YOSYS, when yosys is installed: the Yosys SystemVerilog front end over the same sources
#                       (read_verilog -sv, hierarchy -check, proc, check -assert): the constructs scripts/synth* need.
# Both search hw/ip/prim/rtl for `include files (prim_axi_ports.svh).
function(covis_rtl_checks name)
  cmake_parse_arguments(R "YOSYS" "TOP" "SOURCES;WAIVERS;VERILATOR_ARGS" ${ARGN})
  add_test(NAME ${name}_lint
           COMMAND verilator --lint-only -Wall -I${COVIS_PRIM_RTL_DIR} ${R_VERILATOR_ARGS} --top-module ${R_TOP}
                   ${R_WAIVERS} ${R_SOURCES})
  set_tests_properties(${name}_lint PROPERTIES LABELS unit TIMEOUT 120)
  find_program(COVIS_YOSYS yosys)
  if(R_YOSYS AND COVIS_YOSYS)
    list(JOIN R_SOURCES " " words)
    add_test(NAME ${name}_yosys_parse
             COMMAND ${COVIS_YOSYS} -q -p
                     "read_verilog -sv -I${COVIS_PRIM_RTL_DIR} ${words}; hierarchy -check -top ${R_TOP}; proc; check -assert")
    set_tests_properties(${name}_yosys_parse PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endfunction()
