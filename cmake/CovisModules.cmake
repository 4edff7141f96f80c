# covis_add_module_dirs(<names...>): add_subdirectory() for each listed folder that exists, so that a kernel
# (fast, orb, match, ...) appears in every layer under the same name without touching a shared list.
macro(covis_add_module_dirs)
  foreach(_covis_module ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_covis_module}/CMakeLists.txt)
      add_subdirectory(${_covis_module})
    endif()
  endforeach()
endmacro()

# covis_include_module_files(): include() every *.cmake file of the current folder, in name order; the test and
# benchmark folders use it so each module registers its own suites in its own file.
macro(covis_include_module_files)
  file(GLOB _covis_module_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
  list(SORT _covis_module_files)
  foreach(_covis_file ${_covis_module_files})
    include(${_covis_file})
  endforeach()
endmacro()
