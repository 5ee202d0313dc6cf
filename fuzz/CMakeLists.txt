# Fuzz harnesses of the readers (one per input format). Two ways to build each:
#  - SPHDEM_BUILD_FUZZERS=ON with clang: libFuzzer binaries fuzz_<name> under ASan + UBSan
#    (scripts/fuzz.sh runs them; corpus/<name>/ holds the seeds from data/);
#  - always (with the tests): replay_<name>, the same harness with a plain main, which the test
#    fuzz_regression_<name> runs over regressions/<name>/ (inputs of fixed findings) and the
#    seed corpus, so a fixed crash stays fixed on any compiler.
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
find_package(GDAL QUIET)

function(sphdem_fuzz_target name src)
  cmake_parse_arguments(F "" "EXT" "LINK;DEFS" ${ARGN})
  set(_link sphdem::sphdem ${F_LINK})
  if(SPHDEM_BUILD_FUZZERS)
    add_executable(fuzz_${name} ${src})
    target_link_libraries(fuzz_${name} PRIVATE ${_link})
    target_compile_definitions(fuzz_${name} PRIVATE ${F_DEFS})
    # -g1: line tables for the crash reports, at about half the compile time of -g.
    target_compile_options(fuzz_${name} PRIVATE -g1 -O1 -fno-omit-frame-pointer
      -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
  if(SPHDEM_BUILD_TESTS)
    add_executable(replay_${name} ${src} ${_fuzz_dir}/replay_main.cpp)
    target_link_libraries(replay_${name} PRIVATE ${_link} sphdem_project_options)
    target_compile_definitions(replay_${name} PRIVATE ${F_DEFS})
    set(_inputs ${_fuzz_dir}/corpus/${name})
    if(EXISTS ${_fuzz_dir}/regressions/${name})
      list(APPEND _inputs ${_fuzz_dir}/regressions/${name})
    endif()
    add_test(NAME fuzz_regression_${name} COMMAND replay_${name} ${_inputs})
    set_tests_properties(fuzz_regression_${name} PROPERTIES LABELS "unit;fuzz_regression")
  endif()
endfunction()

sphdem_fuzz_target(stl fuzz_stl.cpp)
sphdem_fuzz_target(asc fuzz_asc.cpp)
sphdem_fuzz_target(checkpoint fuzz_checkpoint.cpp)
sphdem_fuzz_target(restore fuzz_restore.cpp)
if(TARGET sphdem::io)
  sphdem_fuzz_target(scene fuzz_scene.cpp LINK sphdem::io)
endif()
if(TARGET sphdem::vtk)
  sphdem_fuzz_target(mesh_stl fuzz_mesh_vtk.cpp LINK sphdem::vtk DEFS SPHDEM_FUZZ_EXT=".stl")
  sphdem_fuzz_target(obj fuzz_mesh_vtk.cpp LINK sphdem::vtk DEFS SPHDEM_FUZZ_EXT=".obj")
  sphdem_fuzz_target(ply fuzz_mesh_vtk.cpp LINK sphdem::vtk DEFS SPHDEM_FUZZ_EXT=".ply")
endif()
if(GDAL_FOUND)
  sphdem_fuzz_target(geotiff fuzz_geotiff.cpp LINK GDAL::GDAL DEFS SPHDEM_HAVE_GDAL=1)
endif()
