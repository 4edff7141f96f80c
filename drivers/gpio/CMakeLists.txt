# GPIO lines (PL reset, done line, LED) behind an interface; libgpiod 1.6 (pkg-config only, no CMake config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod>=1.6)
add_library(covis_gpio STATIC gpio.cc gpiod_backend.cc)
target_link_libraries(covis_gpio PUBLIC covis_core PRIVATE PkgConfig::LIBGPIOD)
covis_target_defaults(covis_gpio)
