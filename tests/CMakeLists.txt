find_package(GTest REQUIRED)
include(GoogleTest)

# The thesis's pixel-buffer algorithm: oracle for tests and baseline for benchmarks.
# It lives here, never in the library.
file(GLOB FLOURISH_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
if(FLOURISH_REFERENCE_SOURCES)
  add_library(flourish_reference STATIC ${FLOURISH_REFERENCE_SOURCES})
  target_include_directories(flourish_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reference
                                                       ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(flourish_reference PUBLIC flourish_core)
endif()

# One test binary per file under unit/: tests/unit/<name>_test.cpp.
file(GLOB FLOURISH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(source ${FLOURISH_UNIT_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE flourish_project GTest::gtest_main nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  if(TARGET flourish_reference)
    target_link_libraries(${name} PRIVATE flourish_reference)
  endif()
  target_compile_definitions(${name} PRIVATE
    FLOURISH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FLOURISH_BINARY="$<TARGET_FILE:flourish>"
    FLOURISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLOURISH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    FLOURISH_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/golden-failures")
  add_dependencies(${name} flourish)
  # Every test has a time limit: a hang is a failure, not a stalled run.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
# The compressed-SVG test writes gzip data with zlib, as Inkscape does.
if(TARGET svgz_test)
  target_link_libraries(svgz_test PRIVATE ZLIB::ZLIB)
endif()
# The render test reads its outputs back with Cairo and librsvg, as a viewer would.
foreach(reader render_test golden_test cut_test)
  if(TARGET ${reader})
    target_link_libraries(${reader} PRIVATE PkgConfig::CAIRO PkgConfig::RSVG)
  endif()
endforeach()

if(FLOURISH_BUILD_BENCH)
  find_package(benchmark QUIET)
  file(GLOB FLOURISH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(benchmark_FOUND AND FLOURISH_BENCH_SOURCES AND TARGET flourish_reference)
    add_executable(flourish_bench ${FLOURISH_BENCH_SOURCES})
    target_link_libraries(flourish_bench PRIVATE flourish_render flourish_reference benchmark::benchmark)
  endif()
endif()
# The cut and render tests read their files back as XML, as a cutter's software or Inkscape
# does.
foreach(reader cut_test render_test)
  if(TARGET ${reader})
    target_link_libraries(${reader} PRIVATE pugixml::pugixml)
  endif()
endforeach()

# The Inkscape effect run as Inkscape runs it (tests/inkscape/test_extension.py, one CTest a
# test), with Inkscape's own inkex and, for one test, Inkscape itself under Xvfb: Debian's
# inkscape, python3-lxml, python3-numpy, xvfb and xauth (scripts/deps installs them).
set(FLOURISH_INKEX_DIR /usr/share/inkscape/extensions CACHE PATH
  "Inkscape's extensions folder, which holds inkex")
find_program(FLOURISH_INKSCAPE_PROGRAM inkscape)
find_program(FLOURISH_XVFB_RUN xvfb-run)
if(EXISTS ${FLOURISH_INKEX_DIR}/inkex/__init__.py AND EXISTS /usr/bin/python3
   AND FLOURISH_INKSCAPE_PROGRAM AND FLOURISH_XVFB_RUN)
  set(effect_tests ${CMAKE_CURRENT_SOURCE_DIR}/inkscape/test_extension.py)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${effect_tests})
  file(STRINGS ${effect_tests} effect_lines REGEX "^    def test_")
  foreach(line ${effect_lines})
    string(REGEX REPLACE "^    def (test_[a-z0-9_]+).*" "\\1" name "${line}")
    add_test(NAME Inkscape.${name} COMMAND /usr/bin/python3 ${effect_tests} ${name})
    set_tests_properties(Inkscape.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "FLOURISH_COMMAND=$<TARGET_FILE:flourish>;FLOURISH_EXTENSION=${PROJECT_SOURCE_DIR}/inkscape;FLOURISH_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data;PYTHONPATH=${FLOURISH_INKEX_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
elseif(FLOURISH_REQUIRE_INKSCAPE_TESTS)
  message(FATAL_ERROR "The Inkscape effect's tests need Debian's inkscape, python3-lxml, "
    "python3-numpy, xvfb and xauth (scripts/deps installs them)")
else()
  message(STATUS "The Inkscape effect's tests are skipped: no inkscape, inkex or xvfb-run")
endif()
