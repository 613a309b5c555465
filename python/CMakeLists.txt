# The Python package meshspline for /usr/bin/python3: its extension meshspline._meshspline
# (pybind11) and its Python files, put together in <build>/python/meshspline/; its install rule;
# and its unittest suites run by ctest: the package from <build>/python/ on PYTHONPATH, the
# install into a scratch DESTDIR, `pip install .` into a scratch venv, the Dask batch runs.
pybind11_add_module(meshspline_python MODULE meshspline_module.cpp)
set_target_properties(meshspline_python PROPERTIES OUTPUT_NAME _meshspline
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/meshspline)
set(MESHSPLINE_PYTHON_FILES __init__.py batch.py)
foreach(file ${MESHSPLINE_PYTHON_FILES})
  configure_file(meshspline/${file} ${PROJECT_BINARY_DIR}/python/meshspline/${file} COPYONLY)
endforeach()
target_include_directories(meshspline_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshspline_python PRIVATE meshspline meshspline_warnings)
target_compile_definitions(meshspline_python PRIVATE MESHSPLINE_VERSION="${PROJECT_VERSION}")

# `cmake --install <build> --component python` puts the package under the install prefix where
# /usr/bin/python3 imports from for that prefix: its sysconfig platlib relative to the scheme's
# data folder (on Debian lib/python3.X/dist-packages, so /usr/local/lib/python3.X/dist-packages
# under the default prefix), or MESHSPLINE_PYTHON_INSTALL_DIR when given (absolute, or relative
# to the install prefix).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
                OUTPUT_VARIABLE MESHSPLINE_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE
                COMMAND_ERROR_IS_FATAL ANY)
set(MESHSPLINE_PYTHON_INSTALL_DIR "${MESHSPLINE_PYTHON_PLATLIB}" CACHE PATH
    "folder that cmake --install puts the Python package meshspline in")
install(TARGETS meshspline_python LIBRARY DESTINATION ${MESHSPLINE_PYTHON_INSTALL_DIR}/meshspline
        COMPONENT python)
list(TRANSFORM MESHSPLINE_PYTHON_FILES PREPEND meshspline/)
install(FILES ${MESHSPLINE_PYTHON_FILES} DESTINATION ${MESHSPLINE_PYTHON_INSTALL_DIR}/meshspline
        COMPONENT python)

if(MESHSPLINE_BUILD_TESTS)
  foreach(suite meshspline install batch pip)
    add_test(NAME python_${suite}
             COMMAND ${Python3_EXECUTABLE} -m unittest -v test_${suite}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  endforeach()
  set_tests_properties(python_meshspline PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MESHSPLINE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;MESHSPLINE_CLI=$<TARGET_FILE:meshspline-cli>")
  set_tests_properties(python_batch PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MESHSPLINE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
  set_tests_properties(python_pip PROPERTIES ENVIRONMENT
    "MESHSPLINE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MESHSPLINE_CMAKE_BUILD_DIR=${PROJECT_BINARY_DIR};MESHSPLINE_CLI=$<TARGET_FILE:meshspline-cli>;MESHSPLINE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
  set_tests_properties(python_install PROPERTIES ENVIRONMENT
    "CMAKE_COMMAND=${CMAKE_COMMAND};CMAKE_INSTALL_PREFIX=${CMAKE_INSTALL_PREFIX};MESHSPLINE_BUILD_DIR=${PROJECT_BINARY_DIR};MESHSPLINE_PYTHON_PLATLIB=${MESHSPLINE_PYTHON_PLATLIB};MESHSPLINE_PYTHON_INSTALL_DIR=${MESHSPLINE_PYTHON_INSTALL_DIR};MESHSPLINE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
endif()
