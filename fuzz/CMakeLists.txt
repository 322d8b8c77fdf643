# The fuzz targets (docs/reliability.md): every reader of user files and the QP. Each fuzz_NAME.cpp defines
# LLVMFuzzerTestOneInput. With RCBF_FUZZ (clang, `make fuzz`): the libFuzzer program fuzz_NAME. Otherwise (the
# normal build, any compiler): fuzz_replay_NAME, the same target with a plain main (replay_main.cpp) that feeds it
# every file of corpus/NAME, and the CTest test fuzz_corpus_NAME that runs it.
set(RCBF_FUZZ_TARGETS model urdf gait config bounds runs resume qp)
set(RCBF_FUZZ_LIBS_model rcbf_walking_robot)
set(RCBF_FUZZ_LIBS_urdf rcbf_walking_robot)
set(RCBF_FUZZ_LIBS_gait rcbf_walking_gait)
set(RCBF_FUZZ_LIBS_config rcbf_walking_config)
set(RCBF_FUZZ_LIBS_bounds rcbf_walking_config)
set(RCBF_FUZZ_LIBS_runs rcbf_walking_batch)
set(RCBF_FUZZ_LIBS_resume rcbf_walking_batch)
set(RCBF_FUZZ_LIBS_qp rcbf_qp rcbf_core)  # rcbf_core: the data folder of fuzz_common.hpp

if(RCBF_FUZZ)
  add_custom_target(rcbf_fuzzers)
endif()
foreach(t IN LISTS RCBF_FUZZ_TARGETS)
  if(RCBF_FUZZ)
    set(exe fuzz_${t})
    add_executable(${exe} fuzz_${t}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    add_dependencies(rcbf_fuzzers ${exe})
  else()
    set(exe fuzz_replay_${t})
    add_executable(${exe} fuzz_${t}.cpp replay_main.cpp)
    add_test(NAME fuzz_corpus_${t} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz_corpus_${t} PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(${exe} PRIVATE ${RCBF_FUZZ_LIBS_${t}})
  target_compile_definitions(${exe} PRIVATE RCBF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
