cmake_minimum_required(VERSION 3.25)
project(flourish VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(FLOURISH_BUILD_TESTS "Build the tests" ON)
option(FLOURISH_BUILD_BENCH "Build the benchmarks" ON)
option(FLOURISH_BUILD_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz)" OFF)
option(FLOURISH_REQUIRE_INKSCAPE_TESTS
  "Fail to configure when the Inkscape effect's tests cannot run (scripts/test sets it)" OFF)

include(GNUInstallDirs)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# --- core: GLM only -------------------------------------------------------------------
add_library(flourish_core
  src/core/curve.cpp
  src/core/sampling.cpp
  src/core/occupancy.cpp
  src/core/seeding.cpp
  src/core/scatter.cpp
  src/core/fill.cpp
  src/core/balance.cpp
  src/core/mapping.cpp
  src/core/layout.cpp
  src/core/symmetry.cpp
  src/core/regions.cpp
  src/core/validate.cpp
  src/core/error.cpp)
add_library(flourish::core ALIAS flourish_core)
target_include_directories(flourish_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flourish_core PUBLIC glm::glm)
set_target_properties(flourish_core PROPERTIES EXPORT_NAME core OUTPUT_NAME flourish_core)

# --- scene: the scene model and its JSON ------------------------------------------------
add_library(flourish_scene
  src/scene/scene.cpp
  src/scene/scene_json.cpp
  src/scene/layout_json.cpp
  src/scene/json_reader.cpp)
add_library(flourish::scene ALIAS flourish_scene)
target_link_libraries(flourish_scene PUBLIC flourish_core PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(flourish_scene PRIVATE
  FLOURISH_MOTIFS_BUILD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/motifs"
  FLOURISH_MOTIFS_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/flourish/motifs"
  FLOURISH_MOTIFS_BESIDE_BINARY="../${CMAKE_INSTALL_DATADIR}/flourish/motifs")
set_target_properties(flourish_scene PROPERTIES EXPORT_NAME scene OUTPUT_NAME flourish_scene)

# --- svg: SVG geometry (pugixml, private) ----------------------------------------------
add_library(flourish_svg
  src/svg/path_data.cpp
  src/svg/geometry.cpp
  src/svg/reader.cpp
  src/svg/guide.cpp
  src/svg/layers.cpp
  src/svg/svg_xml.cpp
  src/svg/colours.cpp
  src/svg/references.cpp)
add_library(flourish::svg ALIAS flourish_svg)
target_link_libraries(flourish_svg PUBLIC flourish_core PRIVATE pugixml::pugixml ZLIB::ZLIB)
set_target_properties(flourish_svg PROPERTIES EXPORT_NAME svg OUTPUT_NAME flourish_svg)

# --- render: librsvg and Cairo (private) -------------------------------------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
add_library(flourish_render
  src/render/artwork.cpp
  src/render/compose.cpp
  src/render/motif.cpp
  src/render/rsvg_library.cpp)
add_library(flourish::render ALIAS flourish_render)
# librsvg's headers only: the library itself is loaded when first needed (rsvg_library.hpp).
target_include_directories(flourish_render SYSTEM PRIVATE
  $<TARGET_PROPERTY:PkgConfig::RSVG,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(flourish_render PUBLIC flourish_svg PRIVATE PkgConfig::CAIRO ${CMAKE_DL_LIBS})
set_target_properties(flourish_render PROPERTIES EXPORT_NAME render OUTPUT_NAME flourish_render)

# --- cut: outlines for laser and vinyl cutters (Clipper, private) -------------------------
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
# libdime (BSD-3-Clause) writes DXF; Debian ships no pkg-config file or CMake package for
# it, so it is linked by name (a static flourish_cut's consumers link -ldime the same way).
find_library(DIME_LIBRARY dime REQUIRED)
find_path(DIME_INCLUDE_DIR dime/Model.h REQUIRED)
add_library(flourish_cut src/cut/cut.cpp src/cut/dxf.cpp)
add_library(flourish::cut ALIAS flourish_cut)
target_link_libraries(flourish_cut PUBLIC flourish_svg flourish_scene
  PRIVATE PkgConfig::POLYCLIPPING dime)
target_include_directories(flourish_cut SYSTEM PRIVATE ${DIME_INCLUDE_DIR})
set_target_properties(flourish_cut PROPERTIES EXPORT_NAME cut OUTPUT_NAME flourish_cut)

# --- project: opening scenes and guides, drawing their artwork ---------------------------
add_library(flourish_project src/project/project.cpp src/project/plan.cpp)
add_library(flourish::project ALIAS flourish_project)
target_link_libraries(flourish_project PUBLIC flourish_scene flourish_render flourish_cut)
set_target_properties(flourish_project PROPERTIES EXPORT_NAME project OUTPUT_NAME flourish_project)

# --- the command -----------------------------------------------------------------------
add_executable(flourish src/cli/main.cpp)
target_link_libraries(flourish PRIVATE flourish_project CLI11::CLI11)
target_compile_definitions(flourish PRIVATE FLOURISH_VERSION="${PROJECT_VERSION}")

if(FLOURISH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLOURISH_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# --- install and the CMake package -----------------------------------------------------
# `cmake --install` puts the command, the libraries with their public headers, a CMake
# package (find_package(flourish) gives flourish::core, ::scene, ::svg, ::render and
# ::project) and the built-in motifs under the prefix.
include(CMakePackageConfigHelpers)

# The public headers use C++20 (defaulted comparisons), so consumers need it too.
target_compile_features(flourish_core PUBLIC cxx_std_20)

install(TARGETS flourish_core flourish_scene flourish_svg flourish_render flourish_cut
  flourish_project
  EXPORT flourishTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS flourish RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/flourish DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY motifs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/flourish/motifs)

# The Inkscape effect (inkscape/): its .inx, and its script told where the command is
# installed (at install time, so that --prefix and DESTDIR are honoured). Inkscape reads the
# extensions of its own data folder (/usr/share/inkscape/extensions for Debian's) and of
# ~/.config/inkscape/extensions; for another prefix, scripts/install-inkscape-extension
# copies the effect into the second.
set(FLOURISH_INKSCAPE_EXTENSION_DIR "${CMAKE_INSTALL_DATADIR}/inkscape/extensions" CACHE STRING
  "Where cmake --install puts the Inkscape effect, under the prefix unless absolute")
install(FILES inkscape/flourish.inx DESTINATION ${FLOURISH_INKSCAPE_EXTENSION_DIR})
install(CODE "
  set(extensions \"${FLOURISH_INKSCAPE_EXTENSION_DIR}\")
  if(NOT IS_ABSOLUTE \"\${extensions}\")
    set(extensions \"\${CMAKE_INSTALL_PREFIX}/\${extensions}\")
  endif()
  file(READ \"${CMAKE_CURRENT_SOURCE_DIR}/inkscape/flourish.py\" script)
  string(REPLACE \"@FLOURISH_INSTALLED_COMMAND@\"
    \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/flourish\" script \"\${script}\")
  message(STATUS \"Installing: \$ENV{DESTDIR}\${extensions}/flourish.py\")
  file(WRITE \"\$ENV{DESTDIR}\${extensions}/flourish.py\" \"\${script}\")
  file(CHMOD \"\$ENV{DESTDIR}\${extensions}/flourish.py\" PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
")

set(FLOURISH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/flourish)
# Static libraries carry their PRIVATE dependencies (nlohmann_json, pugixml, zlib, Cairo)
# as $<LINK_ONLY:...> in their link interface, so the package must find those
# too; shared ones do not.
get_target_property(FLOURISH_SCENE_TYPE flourish_scene TYPE)
if(FLOURISH_SCENE_TYPE STREQUAL "STATIC_LIBRARY")
  set(FLOURISH_STATIC ON)
else()
  set(FLOURISH_STATIC OFF)
endif()
install(EXPORT flourishTargets NAMESPACE flourish:: DESTINATION ${FLOURISH_CMAKE_DIR})
export(EXPORT flourishTargets NAMESPACE flourish::
  FILE ${CMAKE_CURRENT_BINARY_DIR}/flourishTargets.cmake)
configure_package_config_file(cmake/flourishConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/flourishConfig.cmake
  INSTALL_DESTINATION ${FLOURISH_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flourishConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/flourishConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/flourishConfigVersion.cmake
  DESTINATION ${FLOURISH_CMAKE_DIR})
