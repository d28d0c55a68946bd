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
