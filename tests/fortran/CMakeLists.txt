# The Fortran test program of the ABI (issue 4), built when a Fortran compiler exists.
include(CheckLanguage)
check_language(Fortran)
if(NOT CMAKE_Fortran_COMPILER)
  message(STATUS "ver: no Fortran compiler found; test_abi_fortran is not built")
  return()
endif()
enable_language(Fortran)

add_executable(test_abi_fortran
  ${VER_ABI_MODULE} test_abi.f90 legacy_host.f90 core_ref.cpp)
set_target_properties(test_abi_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules)
target_link_libraries(test_abi_fortran PRIVATE ver_static)
add_dependencies(test_abi_fortran ver_generated)
target_compile_options(test_abi_fortran PRIVATE
  $<$<COMPILE_LANGUAGE:Fortran>:-std=f2018 -Wall -Wextra -Wconversion -Wno-compare-reals -pedantic -fimplicit-none>
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
if(VER_WERROR)
  target_compile_options(test_abi_fortran PRIVATE -Werror)
endif()
ver_set_sanitizers(test_abi_fortran)
add_test(NAME test_abi_fortran COMMAND test_abi_fortran ${PROJECT_SOURCE_DIR}/data/VP_data)
