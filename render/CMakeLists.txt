# Headless rendering (VTK through OSMesa, no X display): field pictures, charts, VTU/PVD output.
# The engine never sees VTK; only this library and what links it do.

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonExecutionModel
  RenderingCore
  RenderingOpenGL2
  RenderingFreeType
  RenderingAnnotation
  InteractionStyle
  RenderingContext2D
  RenderingContextOpenGL2
  ChartsCore
  ViewsContext2D
  FiltersPoints
  IOImage
  IOXML
)
# InteractionStyle: vtkContextView creates an interactor whose default style needs it (else VTK warns).

set(FLUMELAB_RENDER_VTK_MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation VTK::InteractionStyle
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::ChartsCore VTK::ViewsContext2D
  VTK::FiltersPoints VTK::IOImage VTK::IOXML)

# The renderers on any RenderSurface (no context of their own, no OSMesa): the GUI links this.
add_library(flumelab_render_core STATIC
  render_surface.cpp
  rgb_image.cpp
  colormaps.cpp
  field_snapshot.cpp
  frame_layout.cpp
  scene_parts.cpp
  disc_image.cpp
  background_png_writer.cpp
  pressure_frame.cpp
  velocity_frame.cpp
  field_renderer.cpp
  vtu_writer.cpp
)
target_include_directories(flumelab_render_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(flumelab_render_core
  PUBLIC Eigen3::Eigen ${FLUMELAB_RENDER_VTK_MODULES}
  PRIVATE PNG::PNG Threads::Threads)
target_compile_options(flumelab_render_core PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS flumelab_render_core MODULES ${FLUMELAB_RENDER_VTK_MODULES})

# Headless rendering: the OSMesa context, the FieldRenderer that owns one, and the charts.
add_library(flumelab_render STATIC
  osmesa_context.cpp
  offscreen_field_renderer.cpp
  chart_plot.cpp
)
target_include_directories(flumelab_render PUBLIC ${CMAKE_SOURCE_DIR})
# OSMesa comes first on the link line so that libOSMesa is a direct dependency of the executable
# ahead of libGL / libOpenGL (which VTK pulls in): the plain gl* entry points VTK calls then bind
# to OSMesa. OffscreenContext checks this at run time.
target_link_libraries(flumelab_render
  PUBLIC PkgConfig::OSMESA flumelab_render_core Eigen3::Eigen ${FLUMELAB_RENDER_VTK_MODULES} ${CMAKE_DL_LIBS}
  PRIVATE PNG::PNG Threads::Threads)
# The glXGetProcAddressARB shim (osmesa_context.cpp) must be in the executable's dynamic symbol
# table so that libGLEW binds to it instead of libGLX's: force it into the link and export just
# that one symbol from whatever executable links this library (no ENABLE_EXPORTS needed). A
# program with a real GL context (the GUI) must not link this library.
target_link_options(flumelab_render INTERFACE
  "LINKER:--undefined=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB")
target_compile_options(flumelab_render PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS flumelab_render MODULES ${FLUMELAB_RENDER_VTK_MODULES})

# --- tests: a separate Catch2 executable, run with DISPLAY unset ---
find_package(Catch2 2 REQUIRED)
include(Catch)
file(GLOB FLUMELAB_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_render_*.cpp)
add_executable(flumelab_render_tests ${FLUMELAB_RENDER_TEST_SOURCES})
target_link_libraries(flumelab_render_tests PRIVATE flumelab_render flumelab_catch_main)
target_precompile_headers(flumelab_render_tests PRIVATE <catch2/catch.hpp>)
target_compile_options(flumelab_render_tests PRIVATE -Wall -Wextra)
target_compile_definitions(flumelab_render_tests PRIVATE
  FLUMELAB_RENDER_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/test_output")
catch_discover_tests(flumelab_render_tests
  TEST_PREFIX "render."
  EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS fast ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# LABELS fast: scripts/test runs `ctest -L fast` and `-L slow`; without a label these 24 tests
# (about 4 s, 10 s under the sanitizers) ran in no tier.
