# Fuzz targets of the three text readers (docs/robustness.md):
#   vp_data  the VP_data reader (ep_module/vp_data)
#   deck     the mock host's deck parser (driver_stub/hydro/input/deck_parser)
#   path     the path-file parser of `ver point` (driver_stub/point/path_file)
# With VER_FUZZ=ON (clang only, preset `fuzz`): libFuzzer executables fuzz_<target>, run by
# tools/fuzz.sh. With any compiler (tests on): replay_<target>, the same target fed the seed
# corpus (data/) and the saved crashers (fuzz/regressions/<target>/), registered as CTest tests
# so that the regressions run in every CI build, ASan included.
set(fuzz_targets vp_data deck path)
set(fuzz_lib_vp_data ver_static)
set(fuzz_lib_deck ver_hydro)
set(fuzz_lib_path ver_point)
set(fuzz_seeds_vp_data "${PROJECT_SOURCE_DIR}/data/VP_data")
set(fuzz_seeds_deck "${PROJECT_SOURCE_DIR}/data/decks")
set(fuzz_seeds_path "${PROJECT_SOURCE_DIR}/data/paths")

if(VER_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VER_FUZZ=ON needs clang (libFuzzer); use the `fuzz` preset")
endif()

foreach(t IN LISTS fuzz_targets)
  if(VER_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_lib_${t}})
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    ver_set_warnings(fuzz_${t})
    ver_set_sanitizers(fuzz_${t})
  endif()
  if(VER_BUILD_TESTS)
    add_executable(replay_${t} fuzz_${t}.cpp replay_main.cpp)
    target_link_libraries(replay_${t} PRIVATE ${fuzz_lib_${t}} fmt::fmt)
    ver_set_warnings(replay_${t})
    ver_set_sanitizers(replay_${t})
    add_test(NAME fuzz_replay_${t}
      COMMAND replay_${t} ${fuzz_seeds_${t}} "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}")
  endif()
endforeach()
