cmake_minimum_required(VERSION 3.20)
# C is enabled as well as C++: VTK 9.1's exported targets name MPI::MPI_C (through VTK::mpi),
# whose look-up needs the C language.
project(flumelab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -ffp-contract=off: no fused multiply-add reassociation, so results do not depend on inlining.
# -fno-math-errno: sqrt and division vectorise in the pair loops (no errno is ever read).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -ffp-contract=off -fno-math-errno")
# The pair loops vectorise over a particle's Verlet list with gathers; SSE2 (the x86-64 default)
# has none, AVX2/AVX-512 do: on this project's 2-core machine -march=native halves the cost per
# particle-step (README, "Measured decisions"). The binary is built where it runs (scripts/demo,
# scripts/test); turn it off for a portable build. Applied to every target so that Eigen's
# vectorisation (and with it the layout of its types) is the same in all translation units.
option(FLUMELAB_NATIVE_ARCH "Compile for the build machine's instruction set (-march=native)" ON)
if(FLUMELAB_NATIVE_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native FLUMELAB_HAS_MARCH_NATIVE)
  if(FLUMELAB_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer on every target (scripts/test builds the fast
# tests this way in build-sanitize/ after the Release suite). Undefined behaviour aborts the test.
option(FLUMELAB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(FLUMELAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
# HDF5: libvtk9-dev pulls in the MPI build and switches the `hdf5` pkg-config alternative to it,
# so ask for the serial build by its own module name (used by the HDF5 writer; the engine never
# links it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FLUMELAB_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()

# One compiled Catch2 runner for all five test programs (the header's main takes 18 s to compile;
# once instead of five times saves over a minute of each build).
find_package(Catch2 2 REQUIRED)
add_library(flumelab_catch_main STATIC tests/catch_main.cpp)
target_link_libraries(flumelab_catch_main PUBLIC Catch2::Catch2)
# The runner's own speed does not matter (the tests' code is compiled as configured): without
# optimisation it compiles in half the time (7.7 s instead of 14.6 s of CPU).
target_compile_options(flumelab_catch_main PRIVATE -O0)

# Every engine and case file parses Eigen and the same standard headers (1.2 s for <Eigen/Core>
# alone): each library parses them once (a precompiled header), not once per file.
function(flumelab_precompile_common target)
  target_precompile_headers(${target} PRIVATE <Eigen/Core> <algorithm> <cmath> <cstdio> <filesystem>
                            <fstream> <sstream> <stdexcept> <string> <vector>)
endfunction()

add_subdirectory(engine)
if(EXISTS ${CMAKE_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(app)
add_subdirectory(tests)
