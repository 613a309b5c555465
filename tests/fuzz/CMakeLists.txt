# The fuzz harnesses (fuzz_support.hpp says what each checks): with MESHSPLINE_FUZZ (clang,
# scripts/fuzz) libFuzzer executables, otherwise linked with replay_main.cpp. Either way the
# ctest fuzz_<name> runs each of its seeds (files of tests/data and tests/fuzz/seeds/ of its
# format) and of tests/fuzz/corpus/<name>/ (inputs scripts/fuzz kept for their coverage, and
# every input that ever failed) once.
set(MESHSPLINE_FUZZ_HARNESSES
  "read_obj fuzz_read_mesh.cpp .obj" "read_off fuzz_read_mesh.cpp .off"
  "read_ply fuzz_read_mesh.cpp .ply" "read_stl fuzz_read_mesh.cpp .stl"
  "read_points fuzz_read_points.cpp .xyz"
  "read_msp fuzz_read_result.cpp .msp" "read_mspb fuzz_read_result.cpp .mspb"
  "read_step fuzz_read_result.cpp .step" "read_iges fuzz_read_result.cpp .iges"
  "read_msh fuzz_read_hex_mesh.cpp .msh" "read_vtk fuzz_read_hex_mesh.cpp .vtk"
  "build_g2 fuzz_build_mesh.cpp g2" "build_g1 fuzz_build_mesh.cpp g1"
  "build_biquartic fuzz_build_mesh.cpp biquartic" "build_bicubic fuzz_build_mesh.cpp bicubic"
  "build_idw fuzz_build_mesh.cpp idw" "build_ct fuzz_build_points.cpp -")

# FuzzedDataProvider.h, header-only, from clang's resource folder (Debian libclang-common-N-dev),
# copied alone (that folder's other headers are clang's own) for the replay builds with gcc too.
file(GLOB MESHSPLINE_CLANG_INCLUDE_DIRS /usr/lib/llvm-*/lib/clang/*/include)
find_file(FUZZED_DATA_PROVIDER fuzzer/FuzzedDataProvider.h HINTS ${MESHSPLINE_CLANG_INCLUDE_DIRS})
if(NOT FUZZED_DATA_PROVIDER)
  if(MESHSPLINE_FUZZ)
    message(FATAL_ERROR "MESHSPLINE_FUZZ: fuzzer/FuzzedDataProvider.h not found (Debian clang)")
  endif()
  message(STATUS "fuzz harnesses left out: fuzzer/FuzzedDataProvider.h not found (Debian clang)")
  return()
endif()
configure_file(${FUZZED_DATA_PROVIDER} ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzer/FuzzedDataProvider.h
               COPYONLY)

foreach(harness ${MESHSPLINE_FUZZ_HARNESSES})
  separate_arguments(harness)
  list(GET harness 0 name)
  list(GET harness 1 source)
  list(GET harness 2 parameter)
  set(target fuzz_${name})
  if(MESHSPLINE_FUZZ)
    add_executable(${target} ${source})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${source} replay_main.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_include_directories(${target} SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
  target_link_libraries(${target} PRIVATE meshspline meshspline_warnings)
  if(parameter MATCHES "^\\.")
    string(SUBSTRING ${parameter} 1 -1 format)
    target_compile_definitions(${target} PRIVATE MESHSPLINE_FUZZ_EXTENSION="${parameter}")
    file(GLOB_RECURSE inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/*${parameter}
                                               ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${format}/*)
  else()
    target_compile_definitions(${target} PRIVATE MESHSPLINE_FUZZ_METHOD="${parameter}"
                                                 MESHSPLINE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
    set(inputs "")
  endif()
  file(GLOB_RECURSE kept CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  # Files, not folders: a libFuzzer executable runs the files it is given once each, and fuzzes
  # from the folders.
  if(MESHSPLINE_BUILD_TESTS)
    add_test(NAME ${target} COMMAND ${target} ${inputs} ${kept})
    # OpenCASCADE is built without frame pointers: its allocation stacks, which the leak
    # suppressions of .ci/lsan.supp match, need the slow unwinder (as in scripts/fuzz).
    if(MESHSPLINE_SANITIZE AND name MATCHES "^read_(step|iges)$")
      set_tests_properties(${target} PROPERTIES ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0")
    endif()
  endif()
endforeach()
