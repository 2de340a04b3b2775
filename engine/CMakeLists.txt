# The SPH engine: Eigen and OpenMP only (no VTK, no ImGui, no HDF5, no file formats, no case or
# picture settings). sph/: particles, kernels, schemes, passes, neighbour search, the step and the
# time loop; waves/: wave theory and the wavemaker; analysis/: what is measured from a run.
file(GLOB FLUMELAB_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sph/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/waves/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_library(flumelab_engine STATIC ${FLUMELAB_ENGINE_SOURCES})
flumelab_precompile_common(flumelab_engine)
target_include_directories(flumelab_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(flumelab_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
# The engine's loops own the threads (OpenMP in the passes). Eigen's own OpenMP products (the
# nonlinear tank's dense solves) ran one fully nonlinear reference 9 times slower when two test
# processes shared two cores (spinning threads); single-threaded they take the same time either way.
target_compile_definitions(flumelab_engine PUBLIC EIGEN_DONT_PARALLELIZE)
target_compile_options(flumelab_engine PRIVATE -Wall -Wextra)
# GCC 12 reports a false -Wmaybe-uninitialized inside its own AVX-512 headers for Eigen's
# matrix-vector product (the least-squares fits of the reflection analysis, the dense solves of the
# nonlinear tank).
set_source_files_properties(analysis/reflection_analysis.cpp waves/nonlinear_standing_wave.cpp
  PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# Sanitized build (scripts/test's last stage): the nonlinear tank's dense solves (Eigen's blocked
# matrix products) ran 27 times slower under AddressSanitizer, 680 of the sanitized fast tier's
# 1630 test-seconds; that one file is built without it (UndefinedBehaviorSanitizer and Eigen's
# index assertions stay). Measured: the volume-and-energy tank test 136 s -> 17 s.
if(FLUMELAB_SANITIZE)
  set_property(SOURCE waves/nonlinear_standing_wave.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=address)
endif()
