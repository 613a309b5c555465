# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... -DMESH=... -P consumer_test.cmake
# Installs the build into WORK/prefix, configures and builds the consumer project against it with
# find_package(meshspline CONFIG), and runs it on MESH (the cube: 6 patches of 3 x 3 samples).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix
                OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK}/build
                        -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
                OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${WORK}/build/consumer ${MESH} OUTPUT_VARIABLE out COMMAND_ERROR_IS_FATAL ANY)
if(NOT out STREQUAL "6 patches, 54 samples\n")
  message(FATAL_ERROR "the consumer printed '${out}', not '6 patches, 54 samples'")
endif()
