# Three test programs: engine/ links only the engine (no VTK, no case layer), case/ the case and
# validation libraries (no VTK), app/ the commands and the flumelab executable. Tests tagged
# [slow] (whole cases) get the ctest label "slow", [long] (whole cases of several minutes, left out
# of CI) "long", the others "fast" (unit and exact-value tests): `ctest -L fast` runs in about two
# minutes.
find_package(Catch2 2 REQUIRED)
include(Catch)

function(flumelab_test_program target folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} flumelab_catch_main)
  # Every test file includes Catch2's single header (about 1 s of parsing each): parse it once.
  target_precompile_headers(${target} PRIVATE <catch2/catch.hpp>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_compile_definitions(${target} PRIVATE FLUMELAB_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/../shared/reference"
    FLUMELAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    FLUMELAB_EXECUTABLE="$<TARGET_FILE:flumelab>")
  # --warn NoTests: a ctest entry whose name no longer selects its test case (ctest splits names at
  # ';') fails instead of passing without running anything.
  catch_discover_tests(${target} TEST_SPEC "~[slow]~[long]" EXTRA_ARGS --warn NoTests
                       PROPERTIES LABELS fast ENVIRONMENT "OMP_NUM_THREADS=2")
  # Whole cases run one thread each, two at a time (scripts/test: ctest -j 2): on two cores that is
  # faster than two threads one at a time, and the results are the same bits.
  catch_discover_tests(${target} TEST_SPEC "[slow]~[long]" EXTRA_ARGS --warn NoTests
                       PROPERTIES LABELS slow ENVIRONMENT "OMP_NUM_THREADS=1")
  # [long]: whole cases of several minutes each that CI leaves out (`scripts/test -L long`); each
  # has a shorter version in the slow tier and its judged full case in `flumelab validate`.
  catch_discover_tests(${target} TEST_SPEC "[long]" EXTRA_ARGS --warn NoTests
                       PROPERTIES LABELS long ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

flumelab_test_program(flumelab_engine_tests engine flumelab_engine)
flumelab_test_program(flumelab_case_tests case flumelab_validation flumelab_case)
flumelab_test_program(flumelab_app_tests app flumelab_commands)
add_dependencies(flumelab_app_tests flumelab)
add_dependencies(flumelab_case_tests flumelab)
# The GUI (built when GLFW and Dear ImGui are there): its worker-thread run without a display, and
# the window itself in a virtual display (xvfb-run, Debian xvfb).
if(TARGET flumelab-gui)
  flumelab_test_program(flumelab_gui_tests gui flumelab_live flumelab_render_core)
  add_dependencies(flumelab_gui_tests flumelab flumelab-gui)
endif()
