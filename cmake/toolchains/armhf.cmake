# Cross-compiling covis for a Zynq-7000's Cortex-A9 (arm-linux-gnueabihf: ARMv7-A, NEON, hard float) with Debian's
# cross toolchain (crossbuild-essential-armhf) against an armhf Debian tree used as sysroot (scripts/cross makes one
# with mmdebstrap: Debian's armhf -dev packages, libpcl-dev among them, cannot all be installed beside their amd64
# copies). Pass the tree as -DCOVIS_ARMHF_SYSROOT=DIR.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)

set(COVIS_ARMHF_SYSROOT "$ENV{COVIS_ARMHF_SYSROOT}" CACHE PATH "armhf Debian tree with covis's -dev packages")
if(NOT COVIS_ARMHF_SYSROOT OR NOT EXISTS "${COVIS_ARMHF_SYSROOT}/usr/include")
  message(FATAL_ERROR "armhf toolchain: COVIS_ARMHF_SYSROOT='${COVIS_ARMHF_SYSROOT}' is not an armhf tree "
                      "(scripts/cross armhf makes one)")
endif()
# try_compile projects get the variable too.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES COVIS_ARMHF_SYSROOT)

set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(CMAKE_SYSROOT "${COVIS_ARMHF_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH "${COVIS_ARMHF_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The Zynq-7000's CPU: Cortex-A9 with NEON (VFPv3) and the hard-float ABI Debian armhf uses.
# -Wno-psabi: GCC notes that the armhf parameter passing of some std::vector iterators changed in GCC 7.1 (every
# library here is built with GCC 12, so nothing mixes the two ABIs).
set(CMAKE_C_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard -Wno-psabi")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard -Wno-psabi")

# pkg-config (libgpiod) reads only its environment: the armhf .pc files of the tree, never the host's.
set(ENV{PKG_CONFIG_DIR} "")
set(ENV{PKG_CONFIG_LIBDIR} "${COVIS_ARMHF_SYSROOT}/usr/lib/arm-linux-gnueabihf/pkgconfig:${COVIS_ARMHF_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${COVIS_ARMHF_SYSROOT}")

# Debian's VTK (pulled in by PCL's config) asks for MPI::MPI_C; FindMPI cannot run the armhf compiler wrapper, so it
# is told where Open MPI's header and library are in the tree. covis itself uses neither VTK nor MPI.
set(MPI_C_COMPILER "${CMAKE_C_COMPILER}" CACHE FILEPATH "")
set(MPI_C_HEADER_DIR "${COVIS_ARMHF_SYSROOT}/usr/lib/arm-linux-gnueabihf/openmpi/include" CACHE PATH "")
set(MPI_C_LIB_NAMES mpi CACHE STRING "")
set(MPI_mpi_LIBRARY "${COVIS_ARMHF_SYSROOT}/usr/lib/arm-linux-gnueabihf/libmpi.so.40" CACHE FILEPATH "")

# The armhf binaries run on the build machine under user-mode QEMU as the Zynq's CPU, with the tree's loader and
# libraries: ctest puts this in front of every test command that names a target, and gtest_discover_tests lists
# the tests through it (scripts/test-armhf).
find_program(COVIS_QEMU_ARM qemu-arm)
if(COVIS_QEMU_ARM)
  set(CMAKE_CROSSCOMPILING_EMULATOR "${COVIS_QEMU_ARM};-cpu;cortex-a9;-L;${COVIS_ARMHF_SYSROOT}")
endif()
