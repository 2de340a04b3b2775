# The case library (no VTK): the parameter table, presets, structures, building a case, probes,
# run directories and their series (CSV and HDF5), checkpoints, reflection reports. The GUI and the headless commands share it.
file(GLOB FLUMELAB_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/case/*.cpp)
add_library(flumelab_case STATIC ${FLUMELAB_CASE_SOURCES})
flumelab_precompile_common(flumelab_case)
target_include_directories(flumelab_case PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(flumelab_case PUBLIC flumelab_engine PkgConfig::FLUMELAB_HDF5 PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(flumelab_case PRIVATE -Wall -Wextra)
find_package(Threads REQUIRED)
target_link_libraries(flumelab_case PUBLIC Threads::Threads)
# The version and source revision run.h5 records (/meta): the revision at configure time.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE FLUMELAB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FLUMELAB_GIT_REVISION)
  set(FLUMELAB_GIT_REVISION "unknown")
endif()
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/case/run_file.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             FLUMELAB_VERSION="${PROJECT_VERSION}" FLUMELAB_GIT_REVISION="${FLUMELAB_GIT_REVISION}")

# The validation cases (no VTK): hydrostatic tank, dam break and the paper's wave cases, measured
# from their runs' probe series.
file(GLOB FLUMELAB_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
add_library(flumelab_validation STATIC ${FLUMELAB_VALIDATION_SOURCES})
flumelab_precompile_common(flumelab_validation)
target_link_libraries(flumelab_validation PUBLIC flumelab_case)
target_compile_options(flumelab_validation PRIVATE -Wall -Wextra)
target_compile_definitions(flumelab_validation PRIVATE FLUMELAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# A case's pictures without a context of their own (titles, frame options, views of the particles):
# the case library with the renderers on any surface; shared by the headless commands and the GUI.
file(GLOB FLUMELAB_VISUAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/visual/*.cpp)
add_library(flumelab_visual STATIC ${FLUMELAB_VISUAL_SOURCES})
target_link_libraries(flumelab_visual PUBLIC flumelab_case flumelab_render_core)
target_compile_options(flumelab_visual PRIVATE -Wall -Wextra)

# The headless commands: each a thin layer over the case, validation and render libraries.
# flumelab_render (VTK through OSMesa) puts libOSMesa ahead of libGL and exports the
# glXGetProcAddressARB shim from every executable that links it.
file(GLOB FLUMELAB_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(flumelab_commands STATIC ${FLUMELAB_COMMAND_SOURCES})
flumelab_precompile_common(flumelab_commands)
target_link_libraries(flumelab_commands PUBLIC flumelab_validation flumelab_visual flumelab_case flumelab_render)
target_compile_options(flumelab_commands PRIVATE -Wall -Wextra)
# Open MPI (Debian libopenmpi-dev) is optional: with it `mpirun -np N flumelab sweep` spreads the
# cases over the ranks (app/commands/sweep_ranks.cpp); without it the sweep runs in one process.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(flumelab_commands PRIVATE MPI::MPI_CXX)
  target_compile_definitions(flumelab_commands PRIVATE FLUMELAB_WITH_MPI)
  message(STATUS "flumelab: MPI found, sweeps can run over mpirun ranks")
else()
  message(STATUS "flumelab: no MPI (libopenmpi-dev); sweeps run in one process")
endif()

add_executable(flumelab main.cpp)
target_link_libraries(flumelab PRIVATE flumelab_commands CLI11::CLI11)

# The GUI (GLFW + OpenGL 3 + Dear ImGui from Debian's libimgui-dev, which ships the GLFW and
# OpenGL 3 backends). It links the renderers on any surface (flumelab_render_core) but not the
# headless flumelab_render: OSMesa first on the link line and the exported glXGetProcAddressARB
# shim would take over the window's real GL context. `flumelab gui` starts this program.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FLUMELAB_GLFW IMPORTED_TARGET glfw3)
pkg_check_modules(FLUMELAB_IMGUI IMPORTED_TARGET imgui)
find_package(OpenGL COMPONENTS OpenGL)
if(FLUMELAB_GLFW_FOUND AND FLUMELAB_IMGUI_FOUND AND OpenGL_OpenGL_FOUND)
  add_library(flumelab_live STATIC gui/live_simulation.cpp)
  target_link_libraries(flumelab_live PUBLIC flumelab_visual flumelab_case)
  target_compile_options(flumelab_live PRIVATE -Wall -Wextra)

  add_executable(flumelab-gui gui/gui_main.cpp gui/gui_app.cpp gui/field_view.cpp gui/parameter_panel.cpp
                              gui/probe_plots.cpp)
  target_include_directories(flumelab-gui PRIVATE /usr/include/imgui/backends)
  target_link_libraries(flumelab-gui PRIVATE flumelab_live flumelab_visual PkgConfig::FLUMELAB_IMGUI
                        PkgConfig::FLUMELAB_GLFW OpenGL::OpenGL CLI11::CLI11 ${CMAKE_DL_LIBS})
  target_compile_definitions(flumelab-gui PRIVATE FLUMELAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(flumelab-gui PRIVATE -Wall -Wextra)
  message(STATUS "flumelab: GUI (flumelab-gui) with GLFW and Dear ImGui")
else()
  message(STATUS "flumelab: no GUI (needs libglfw3-dev, libimgui-dev and OpenGL)")
endif()
