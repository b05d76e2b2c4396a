# libFuzzer targets (clang): the scenario, primitive library and plan readers, the gait and trace readers,
# the map readers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TENSEGRONE_FUZZ needs clang (CXX=clang++)")
endif()
foreach(name scenario_reader primitives_reader plan_reader sim_readers map_readers)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${TENSEGRONE_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE tensegrone_io)
endforeach()
target_link_libraries(fuzz_primitives_reader PRIVATE tensegrone_tensegrity)
# Coverage for libFuzzer where the readers are.
foreach(lib tensegrone_core tensegrone_io tensegrone_tensegrity)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
