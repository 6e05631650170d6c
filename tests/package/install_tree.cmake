# `cmake --install` into an empty prefix installs the public headers (the generated ABI header
# and Fortran module, the C++ API and the generated views it uses), the libraries, their CMake
# package files, the VP_data file, the `ver` tool and the Python module `ver_model` (where
# pybind11 was found; it then imports from the prefix alone), and nothing else; the installed
# header and module are byte for byte the files the build generated.
# Arguments: VER_BUILD_DIR, WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${VER_BUILD_DIR}" --prefix "${WORK_DIR}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
file(GLOB_RECURSE installed RELATIVE "${WORK_DIR}" LIST_DIRECTORIES false "${WORK_DIR}/*")
list(SORT installed)
set(headers "")
set(unexpected "")
foreach(f IN LISTS installed)
  message(STATUS "installed: ${f}")
  if(f MATCHES "^include/")
    list(APPEND headers "${f}")
  elseif(NOT f MATCHES "^(bin/ver|lib[^/]*/libver\\.(a|so(\\.[0-9]+)*)|lib[^/]*/cmake/ver/ver[A-Za-z-]*\\.cmake|share/ver/VP_data|lib[^/]*/python3/dist-packages/ver_model/(__init__\\.py|_core\\.[A-Za-z0-9_.-]+\\.so))$")
    list(APPEND unexpected "${f}")
  endif()
endforeach()
set(public include/ver/abi/ver_abi.f90 include/ver/abi/ver_abi.h include/ver/api/ver.hpp
    include/ver/isv/state.hpp)
if(NOT headers STREQUAL public)
  message(FATAL_ERROR "installed headers: ${headers}\nexpected exactly: ${public}")
endif()
if(unexpected)
  message(FATAL_ERROR "installed files that are neither public headers nor the library: ${unexpected}")
endif()
foreach(f abi/ver_abi.h abi/ver_abi.f90 isv/state.hpp)
  file(SHA256 "${WORK_DIR}/include/ver/${f}" installed_hash)
  file(SHA256 "${VER_BUILD_DIR}/generated/${f}" built_hash)
  if(NOT installed_hash STREQUAL built_hash)
    message(FATAL_ERROR "installed ${f} differs from the build's generated file")
  endif()
endforeach()
# The Python module: installed when the build made it, and importable from the prefix alone
# (its VP_data the installed one).
file(GLOB built_module "${VER_BUILD_DIR}/python/ver_model/_core*.so")
file(GLOB installed_module "${WORK_DIR}/lib*/python3/dist-packages/ver_model/_core*.so")
if(built_module AND NOT installed_module)
  message(FATAL_ERROR "the build made the Python module ver_model but did not install it")
endif()
if(installed_module)
  get_filename_component(site "${installed_module}" DIRECTORY)
  get_filename_component(site "${site}" DIRECTORY)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${site}" /usr/bin/python3 -c
      "import ver_model as vm; m = vm.material('SAND', '${WORK_DIR}/share/ver/VP_data'); print(vm.__file__, m.params()['RHO'], vm.eos_temperature(m, [0.4], [300.0])['status'][0])"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "^${site}/ver_model/__init__.py 0.4 0\n$")
    message(FATAL_ERROR "the installed ver_model does not import from ${site}: ${out}${err}")
  endif()
endif()
file(GLOB config "${WORK_DIR}/lib*/cmake/ver/verConfig.cmake")
file(READ "${config}" config_text)
if(config_text MATCHES "find_dependency|find_package")
  message(FATAL_ERROR "verConfig.cmake looks for a dependency")
endif()
file(GLOB targets "${WORK_DIR}/lib*/cmake/ver/verTargets*.cmake")
foreach(t IN LISTS targets)
  file(READ "${t}" targets_text)
  if(targets_text MATCHES "fmt::|Eigen3::")
    message(FATAL_ERROR "${t} links fmt or Eigen")
  endif()
endforeach()
