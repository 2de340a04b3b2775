find_package(Catch2 2 REQUIRED)
include(Catch)
file(GLOB FLUMELAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(flumelab_tests catch_main.cpp ${FLUMELAB_TEST_SOURCES})
target_link_libraries(flumelab_tests PRIVATE flumelab_app Catch2::Catch2)
target_compile_definitions(flumelab_tests PRIVATE FLUMELAB_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/../shared/reference"
  FLUMELAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FLUMELAB_EXECUTABLE="$<TARGET_FILE:flumelab>")
catch_discover_tests(flumelab_tests PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
add_dependencies(flumelab_tests flumelab)
