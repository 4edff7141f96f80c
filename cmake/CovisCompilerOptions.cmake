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
endif()

# covis_target_defaults(target): warnings on for code we own (not for generated Verilator sources).
function(covis_target_defaults target)
  target_link_libraries(${target} PRIVATE covis_compile_options)
endfunction()
