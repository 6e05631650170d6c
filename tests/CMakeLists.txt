find_package(GTest REQUIRED)
include(GoogleTest)
# The tests' scratch files (GoogleTest's TempDir()) under this build tree, not a shared /tmp:
# two build trees (or a clean clone's CI next to a working tree) never write the same folder.
set(VER_TEST_TMPDIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY "${VER_TEST_TMPDIR}")
file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(source IN LISTS test_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ver_static GTest::gtest_main)
  if(name MATCHES "^test_hydro")  # the mock host hydrocode (and the tool, for test_hydro_cli)
    target_link_libraries(${name} PRIVATE ver_hydro)
    if(name MATCHES "^test_hydro2d")  # the 2D host
      target_link_libraries(${name} PRIVATE ver_hydro2d)
    endif()
    if(name MATCHES "^test_hydro(_cli|_study|_run_folder|2d_run)$" AND TARGET ver_cli)
      target_compile_definitions(${name} PRIVATE VER_CLI_PATH="$<TARGET_FILE:ver_cli>")
      add_dependencies(${name} ver_cli)
    endif()
  endif()
  if(name MATCHES "^test_point")  # the material-point driver (and the tool, for test_point_cli)
    target_link_libraries(${name} PRIVATE ver_point)
    if(name STREQUAL "test_point_cli" AND TARGET ver_cli)
      target_compile_definitions(${name} PRIVATE VER_CLI_PATH="$<TARGET_FILE:ver_cli>")
      add_dependencies(${name} ver_cli)
    endif()
  endif()
  target_compile_definitions(${name} PRIVATE VER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VER_DATA_DIR="${PROJECT_SOURCE_DIR}/data" VER_PROJECT_VERSION="${PROJECT_VERSION}")
  ver_set_warnings(${name})
  ver_use_pch(${name} test)
  ver_light_optimisation(${name} test)
  ver_set_sanitizers(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "TEST_TMPDIR=${VER_TEST_TMPDIR}")
endforeach()

# The generator test reruns the generator and compares its output with the build's.
target_compile_definitions(test_abi_layout PRIVATE VER_ABI_GEN="$<TARGET_FILE:ver_abi_gen>"
  VER_GENERATED_DIR="${VER_GENERATED_DIR}")
add_dependencies(test_abi_layout ver_abi_gen)

# The ABI's threaded test uses std::thread; the Fortran test program (when gfortran exists).
find_package(Threads REQUIRED)
target_link_libraries(test_abi_threads PRIVATE Threads::Threads)
add_subdirectory(fortran)

# The installed package, consumed by a separate project (not under sanitizers: the consumer is
# built with plain flags).
if(NOT VER_SANITIZE)
  add_test(NAME package_consumer
    COMMAND ${CMAKE_COMMAND} -DVER_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DVER_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package
      -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)
  add_test(NAME install_tree
    COMMAND ${CMAKE_COMMAND} -DVER_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_tree
      -P ${CMAKE_CURRENT_SOURCE_DIR}/package/install_tree.cmake)
endif()
# test_cli runs the ver executable
if(TARGET test_cli AND TARGET ver_cli)
  target_compile_definitions(test_cli PRIVATE VER_CLI_PATH="$<TARGET_FILE:ver_cli>")
  add_dependencies(test_cli ver_cli)
endif()

# The ejecta extractor of `ver ejecta` (driver_stub/cli/cmd_ejecta_*.cpp): its pure functions and
# VTK reader compiled into the test, the 2D host's VTK writer read back.
target_sources(test_ejecta PRIVATE ${PROJECT_SOURCE_DIR}/driver_stub/cli/cmd_ejecta_shape.cpp
  ${PROJECT_SOURCE_DIR}/driver_stub/cli/cmd_ejecta_vtk.cpp)
target_link_libraries(test_ejecta PRIVATE ver_hydro ver_hydro2d)

# The buried-charge set's script in its CI mode (one small deck, seconds): decks, ver run, ver
# ejecta (docs/buried_charge.md).
if(TARGET ver_cli)
  add_test(NAME buried_charge_quick
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/buried-charge.sh --quick --ver $<TARGET_FILE:ver_cli>
      --out ${CMAKE_CURRENT_BINARY_DIR}/buried_charge_quick)
  set_tests_properties(buried_charge_quick PROPERTIES TIMEOUT 300)
endif()
