# ver_model: the Python module (pybind11, Debian pybind11-dev / python3-pybind11) over the C++
# API (ver_static, ver_point). Built when pybind11 is found and not under sanitizers;
# importable from the build tree (PYTHONPATH=build/<preset>/python) and installed into
# <prefix>/lib/python3/dist-packages/ver_model. Tested by pytest through CTest.
if(VER_SANITIZE)
  return()  # a sanitized extension module would need the sanitizer runtime preloaded
endif()
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)  # Debian's, with NumPy (not a pyenv python3 on PATH)
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python module ver_model is not built")
  return()
endif()
pybind11_add_module(ver_python MODULE NO_EXTRAS ver_module.cpp)  # NO_EXTRAS: no LTO
set_target_properties(ver_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python/ver_model")
target_link_libraries(ver_python PRIVATE ver_static ver_point ver_version)
configure_file(ver_model/__init__.py "${PROJECT_BINARY_DIR}/python/ver_model/__init__.py" COPYONLY)
set(VER_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/ver_model")
install(TARGETS ver_python LIBRARY DESTINATION "${VER_PYTHON_DIR}")
install(FILES ver_model/__init__.py DESTINATION "${VER_PYTHON_DIR}")
if(VER_BUILD_TESTS)
  add_test(NAME python_module
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "VER_VP_DATA=${PROJECT_SOURCE_DIR}/data/VP_data"
    "VER_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(TARGET ver_cli)
    list(APPEND env "VER_CLI=$<TARGET_FILE:ver_cli>")  # the results compared with `ver point`
  endif()
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 ENVIRONMENT "${env}")
endif()
