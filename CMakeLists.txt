cmake_minimum_required(VERSION 3.25)
project(meshspline VERSION 0.1.0 LANGUAGES CXX)

option(MESHSPLINE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MESHSPLINE_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(MESHSPLINE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MESHSPLINE_WERROR "Treat compiler warnings as errors (CI does)" OFF)
option(MESHSPLINE_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tinyobjloader REQUIRED)

add_library(meshspline_warnings INTERFACE)
target_compile_options(meshspline_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(MESHSPLINE_WERROR)
  target_compile_options(meshspline_warnings INTERFACE -Werror)
endif()
if(MESHSPLINE_SANITIZE)
  target_compile_options(meshspline_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                       -fno-sanitize-recover=undefined)
  target_link_options(meshspline_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(MESHSPLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT MESHSPLINE_SANITIZE)
    message(FATAL_ERROR "MESHSPLINE_FUZZ needs clang and MESHSPLINE_SANITIZE (scripts/fuzz sets both)")
  endif()
  # Copied under a name with its hash, so that ccache, which does not read the list, compiles
  # again when it changes.
  set(ignorelist ${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
  file(SHA1 ${ignorelist} ignorelist_sha1)
  set(ignorelist_copy ${PROJECT_BINARY_DIR}/coverage_ignorelist-${ignorelist_sha1}.txt)
  configure_file(${ignorelist} ${ignorelist_copy} COPYONLY)
  target_compile_options(meshspline_warnings INTERFACE -fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${ignorelist_copy})
endif()

if(MESHSPLINE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Each folder of src/ is one layer of the data flow (see ARCHITECTURE.md) and one static
# library, meshspline_<layer>, that links only the layers below it. Public headers live in
# include/meshspline/, private ones beside their sources. tests/<layer>/*.cpp form one GoogleTest
# executable per layer, so a layer's tests build without the layers above it (TEST_DEPENDS adds
# a layer that only the tests use).
function(meshspline_add_layer layer)
  cmake_parse_arguments(ARG "" "" "DEPENDS;PRIVATE_LIBS;TEST_DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  set(target meshspline_${layer})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  list(TRANSFORM ARG_DEPENDS PREPEND meshspline_)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen ${ARG_DEPENDS}
                                   PRIVATE meshspline_warnings ${ARG_PRIVATE_LIBS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE CXX)

  file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${layer}/*.cpp)
  if(MESHSPLINE_BUILD_TESTS AND tests)
    add_executable(${layer}_tests ${tests})
    target_include_directories(${layer}_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
    list(TRANSFORM ARG_TEST_DEPENDS PREPEND meshspline_)
    target_link_libraries(${layer}_tests PRIVATE ${target} ${ARG_TEST_DEPENDS} meshspline_warnings GTest::gtest_main
                                                 nlohmann_json::nlohmann_json)
    target_compile_definitions(${layer}_tests PRIVATE
      MESHSPLINE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
    gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 120)
  endif()
endfunction()

meshspline_add_layer(base)
meshspline_add_layer(spline DEPENDS base PRIVATE_LIBS TBB::tbb)
meshspline_add_layer(mesh DEPENDS base
  PRIVATE_LIBS CGAL::CGAL tinyobjloader::tinyobjloader_double nlohmann_json::nlohmann_json)
meshspline_add_layer(clough_tocher DEPENDS spline mesh PRIVATE_LIBS CGAL::CGAL TBB::tbb
  TEST_DEPENDS analysis)  # its tests cut Clough-Tocher results with plane sections
# Debian's libosd-dev ships a broken CMake config: the library and headers are found directly.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/version.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
meshspline_add_layer(subdivision DEPENDS mesh PRIVATE_LIBS ${OPENSUBDIV_CPU_LIBRARY}
  TEST_DEPENDS analysis)  # its tests sample the curvature of the limit surface
target_include_directories(meshspline_subdivision SYSTEM PRIVATE ${OPENSUBDIV_INCLUDE_DIR})
meshspline_add_layer(analysis DEPENDS spline mesh subdivision
  PRIVATE_LIBS TBB::tbb nlohmann_json::nlohmann_json CGAL::CGAL
  TEST_DEPENDS coons biquartic)  # its tests check Coons and biquartic builds of the corpus
meshspline_add_layer(coons DEPENDS spline mesh PRIVATE_LIBS TBB::tbb)
meshspline_add_layer(biquartic DEPENDS spline mesh coons PRIVATE_LIBS TBB::tbb)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)  # libgmsh-dev ships no CMake config
find_library(GMSH_LIBRARY gmsh REQUIRED)
meshspline_add_layer(hexmesh DEPENDS spline mesh biquartic analysis base PRIVATE_LIBS ${GMSH_LIBRARY})
target_include_directories(meshspline_hexmesh SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
if(TARGET hexmesh_tests)  # the tests read the written .msh back with Gmsh
  target_link_libraries(hexmesh_tests PRIVATE ${GMSH_LIBRARY})
endif()
find_package(OpenCASCADE REQUIRED)
set(MESHSPLINE_OCCT_LIBS TKernel TKMath TKG3d TKGeomBase TKBRep TKTopAlgo TKGeomAlgo TKShHealing
  TKXSBase TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES TKBool TKPrim TKMesh)
find_package(ZLIB REQUIRED)  # CRC-32 of the .mspb documents
meshspline_add_layer(io DEPENDS spline mesh analysis base
  PRIVATE_LIBS nlohmann_json::nlohmann_json CGAL::CGAL ${MESHSPLINE_OCCT_LIBS} ZLIB::ZLIB TBB::tbb)
target_include_directories(meshspline_io SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
if(TARGET io_tests)  # the tests read files back with OpenCASCADE and CGAL directly
  target_include_directories(io_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(io_tests PRIVATE CGAL::CGAL ${MESHSPLINE_OCCT_LIBS})
endif()
find_package(PNG REQUIRED)
meshspline_add_layer(render DEPENDS spline mesh analysis base
  PRIVATE_LIBS PNG::PNG TBB::tbb nlohmann_json::nlohmann_json TEST_DEPENDS coons)
# The viewer page's template (src/render/viewer.html) as a string constant of the render layer.
file(READ ${PROJECT_SOURCE_DIR}/src/render/viewer.html MESHSPLINE_VIEWER_HTML)
configure_file(src/render/viewer_html.hpp.in ${PROJECT_BINARY_DIR}/generated/render/viewer_html.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/render/viewer.html)
target_include_directories(meshspline_render PRIVATE ${PROJECT_BINARY_DIR}/generated)

add_library(meshspline INTERFACE)
add_library(meshspline::meshspline ALIAS meshspline)
target_link_libraries(meshspline INTERFACE meshspline_hexmesh)
target_link_libraries(meshspline INTERFACE meshspline_spline meshspline_mesh meshspline_subdivision meshspline_analysis
                                           meshspline_io meshspline_clough_tocher meshspline_coons
                                           meshspline_biquartic meshspline_render)

# Only the public headers: the API test (tests/api/) and the Python module (python/), which is
# built for /usr/bin/python3 when its development files and pybind11 are found (not under the
# sanitizers: the interpreter does not load their runtime).
file(GLOB MESHSPLINE_API_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/api/*.cpp)
if(MESHSPLINE_BUILD_TESTS AND MESHSPLINE_API_TESTS)
  add_executable(api_tests ${MESHSPLINE_API_TESTS})
  target_link_libraries(api_tests PRIVATE meshspline meshspline_warnings GTest::gtest_main)
  target_include_directories(api_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/support/
  target_compile_definitions(api_tests PRIVATE MESHSPLINE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 120)
endif()
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development)
if(Python3_Development_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND AND NOT MESHSPLINE_SANITIZE)
  option(MESHSPLINE_BUILD_PYTHON "Build the Python module meshspline" ON)
else()
  option(MESHSPLINE_BUILD_PYTHON "Build the Python module meshspline" OFF)
endif()
if(MESHSPLINE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

file(GLOB MESHSPLINE_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cpp)
add_executable(meshspline-cli ${MESHSPLINE_CLI_SOURCES})
set_target_properties(meshspline-cli PROPERTIES OUTPUT_NAME meshspline)
target_include_directories(meshspline-cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshspline-cli PRIVATE meshspline meshspline_warnings CLI11::CLI11
                                             nlohmann_json::nlohmann_json)

# End-to-end tests drive the CLI binary.
file(GLOB MESHSPLINE_CLI_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cli/*.cpp)
if(MESHSPLINE_BUILD_TESTS AND MESHSPLINE_CLI_TESTS)
  add_executable(cli_tests ${MESHSPLINE_CLI_TESTS})
  target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(cli_tests PRIVATE meshspline meshspline_warnings GTest::gtest_main
                                          nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_tests PRIVATE MESHSPLINE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
                                               MESHSPLINE_CLI="$<TARGET_FILE:meshspline-cli>")
  add_dependencies(cli_tests meshspline-cli)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 120)
  # The installed package as a project outside the tree uses it (find_package(meshspline CONFIG));
  # not under the sanitizers, whose flags the installed static libraries would carry.
  if(NOT MESHSPLINE_SANITIZE)
    add_test(NAME cmake_package
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/install/consumer
                     -DWORK=${PROJECT_BINARY_DIR}/package-test
                     -DMESH=${PROJECT_SOURCE_DIR}/examples/cube.obj
                     -P ${PROJECT_SOURCE_DIR}/tests/install/consumer_test.cmake)
  endif()
  # The viewer page in Debian's chromium, headless (not under the sanitizers: the browser
  # checks the page, the CLI tests check the command).
  if(NOT MESHSPLINE_SANITIZE)
    add_test(NAME viewer_browser COMMAND ${Python3_EXECUTABLE} -m unittest -v test_viewer
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/browser)
    set_tests_properties(viewer_browser PROPERTIES ENVIRONMENT
      "MESHSPLINE_CLI=$<TARGET_FILE:meshspline-cli>;MESHSPLINE_SOURCE_DIR=${PROJECT_SOURCE_DIR};VIEWER_TEST_DIR=${PROJECT_BINARY_DIR}/viewer-test")
  endif()
  # Damaged files of every format the CLI reads: no crash, no hang (scripts/mutation-fuzz).
  add_test(NAME mutation_fuzz
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutation-fuzz --count 200
                   --binary $<TARGET_FILE:meshspline-cli> --keep ${PROJECT_BINARY_DIR}/fuzz-findings)
endif()

if(MESHSPLINE_BUILD_TESTS OR MESHSPLINE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(MESHSPLINE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB MESHSPLINE_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  if(MESHSPLINE_BENCH_SOURCES)
    add_executable(meshspline_bench ${MESHSPLINE_BENCH_SOURCES})
    target_include_directories(meshspline_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(meshspline_bench PRIVATE meshspline meshspline_warnings benchmark::benchmark_main)
    target_compile_definitions(meshspline_bench PRIVATE MESHSPLINE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
    # bench_vs_opensubdiv.cpp runs OpenSubdiv's Far API as the speed peer.
    target_include_directories(meshspline_bench SYSTEM PRIVATE ${OPENSUBDIV_INCLUDE_DIR})
    target_link_libraries(meshspline_bench PRIVATE ${OPENSUBDIV_CPU_LIBRARY} TBB::tbb)
  endif()
endif()

include(GNUInstallDirs)
install(TARGETS meshspline meshspline_warnings meshspline_base meshspline_spline meshspline_mesh meshspline_subdivision
                meshspline_analysis
                meshspline_io meshspline_clough_tocher meshspline_coons meshspline_biquartic meshspline_render meshspline-cli
        EXPORT meshsplineTargets)
install(TARGETS meshspline_hexmesh EXPORT meshsplineTargets)
install(DIRECTORY include/meshspline DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT meshsplineTargets NAMESPACE meshspline:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshspline)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/meshspline-config.cmake.in
                              ${PROJECT_BINARY_DIR}/meshspline-config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshspline)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meshspline-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meshspline-config.cmake
              ${PROJECT_BINARY_DIR}/meshspline-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshspline)
