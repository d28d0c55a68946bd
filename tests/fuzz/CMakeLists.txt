# libFuzzer targets, one per input lab2road parses (LAB2ROAD_FUZZ=ON, clang): scripts/fuzz runs them.
set(LAB2ROAD_FUZZ_TARGETS
  fuzz_vehicle_json fuzz_model_json fuzz_trip_csv fuzz_bags_csv fuzz_study fuzz_fleet_csv fuzz_sumocfg
  fuzz_network fuzz_fcd)
foreach(target ${LAB2ROAD_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE lab2road_coupling)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${LAB2ROAD_FUZZ_TARGETS})

# In the instrumented tree's suite (scripts/test-sanitizers): each target replays its seed corpus once
# (-runs=0: the corpus is loaded and run, no new inputs), so every past finding kept there is a
# regression test on each CI run, besides scripts/fuzz's timed search.
if(LAB2ROAD_BUILD_TESTS)
  foreach(target ${LAB2ROAD_FUZZ_TARGETS})
    string(REPLACE "fuzz_" "" input ${target})
    add_test(NAME FuzzCorpus.${input}
             COMMAND ${target} -runs=0 -timeout=10 -rss_limit_mb=2048 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endforeach()
endif()
