# Installs the build tree into a scratch prefix, configures and builds tests/package against it,
# and runs the consumers (C++ shared and static; the C and, with gfortran, Fortran ABI hosts).
# Arguments: VER_BUILD_DIR, VER_SOURCE_DIR, WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install "${VER_BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} -S "${VER_SOURCE_DIR}/tests/package" -B "${WORK_DIR}/build" -G Ninja
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix"
    # find_package(ver) must need neither fmt nor Eigen
    -DCMAKE_DISABLE_FIND_PACKAGE_fmt=ON -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
foreach(exe consumer_shared consumer_static consumer_abi_c consumer_abi_fortran)
  if(exe STREQUAL "consumer_abi_fortran" AND NOT EXISTS "${WORK_DIR}/build/${exe}")
    message(STATUS "no Fortran compiler: ${exe} was not built")
    continue()
  endif()
  run("${WORK_DIR}/build/${exe}" "${WORK_DIR}/prefix/share/ver/VP_data")
endforeach()
