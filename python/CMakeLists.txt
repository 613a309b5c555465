# The Python module meshspline (pybind11) for /usr/bin/python3, built into <build>/python/,
# and its unittest suite run by ctest with that folder on PYTHONPATH.
pybind11_add_module(meshspline_python MODULE meshspline_module.cpp)
set_target_properties(meshspline_python PROPERTIES OUTPUT_NAME meshspline
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(meshspline_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshspline_python PRIVATE meshspline meshspline_warnings)

if(MESHSPLINE_BUILD_TESTS)
  add_test(NAME python_meshspline
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_meshspline
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_meshspline PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MESHSPLINE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;MESHSPLINE_CLI=$<TARGET_FILE:meshspline-cli>")
endif()
