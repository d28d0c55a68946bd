find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests mirror src/: tests/src/X_test.cpp tests src/X.cpp.
add_executable(model_tests
  src/environment_test.cpp
  src/road_load_test.cpp
  src/wheels_test.cpp
  src/engine_test.cpp
  src/fuel_test.cpp
  src/high_load_test.cpp
  src/drivetrain_test.cpp
  src/gearbox_test.cpp
  src/thermal_test.cpp
  src/electrics_test.cpp
  src/air_conditioning_test.cpp
  src/battery_test.cpp
  src/electric_machine_test.cpp
  src/power_electronics_test.cpp
  src/charger_test.cpp
  src/electric_drive_test.cpp
  src/battery_thermal_test.cpp
  src/cabin_climate_test.cpp
  src/power_split_test.cpp
  src/motor_position_test.cpp
  src/ecms_test.cpp
  src/hybrid_step_test.cpp
  src/generic_hybrid_test.cpp
  src/charge_balance_test.cpp
  src/generic_electric_test.cpp
  src/effects_test.cpp
  src/generic_calibration_test.cpp
  src/io/vehicle_json_test.cpp
  src/io/vehicle_classes_test.cpp
  src/io/trip_csv_test.cpp
  src/io/bags_csv_test.cpp
  src/io/cycles_test.cpp
  src/io/atomic_file_test.cpp
  src/io/output_text_test.cpp
  src/io/input_file_test.cpp
  src/io/json_text_test.cpp
  src/io/range_test.cpp
  src/vehicle_model_test.cpp
  src/simulation_test.cpp
  src/key_off_test.cpp
  src/signal_quality_test.cpp
  src/validation_test.cpp
  src/calibration_test.cpp
  src/calibration/residuals_test.cpp
  src/calibration/prepare_test.cpp
  src/calibration/gears_test.cpp
  src/calibration/converter_test.cpp
  src/calibration/electrics_test.cpp
  src/calibration/willans_test.cpp
  src/calibration/high_load_test.cpp
  src/calibration/co2_choices_test.cpp
  src/calibration/hybrid_battery_test.cpp
  src/calibration/hybrid_electrics_test.cpp
  src/calibration/hybrid_guard_test.cpp
  src/calibration/hybrid_load_test.cpp
  src/calibration/hybrid_motor_test.cpp
  src/calibration/hybrid_ecms_test.cpp
  src/calibration/hybrid_fuel_test.cpp
  src/calibration/hybrid_demo_test.cpp
  src/io/model_json_test.cpp
  src/diagnosis_generator_test.cpp
  src/diagnosis_electric_generator_test.cpp
  src/diagnosis_hybrid_generator_test.cpp
  src/diagnosis_test.cpp
  src/diagnosis/locate_test.cpp
  src/diagnosis/trips_test.cpp
  src/spec_property_test.cpp
)
target_link_libraries(model_tests PRIVATE lab2road_model Ceres::ceres GTest::gtest_main)
target_include_directories(model_tests PRIVATE src)  # tests/src/calibration/ includes test_vehicles.hpp
target_compile_definitions(model_tests PRIVATE
  LAB2ROAD_DATA_DIR="${LAB2ROAD_DATA_DIR}"
  LAB2ROAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)

# The SUMO the tests run and whose schemas they check against: the configuring shell's SUMO_HOME,
# else the build's default (Debian's /usr/share/sumo).
if(DEFINED ENV{SUMO_HOME} AND NOT "$ENV{SUMO_HOME}" STREQUAL "")
  set(LAB2ROAD_TEST_SUMO_HOME "$ENV{SUMO_HOME}")
else()
  set(LAB2ROAD_TEST_SUMO_HOME "${LAB2ROAD_SUMO_HOME}")
endif()

# Tests of the command-line tool run the built executable, as a user does.
add_executable(cli_tests plugin/cli_cycle_test.cpp plugin/cli_calibrate_test.cpp plugin/cli_calibrate_hybrid_test.cpp plugin/run_test.cpp plugin/cli_diagnose_test.cpp
  plugin/cli_study_test.cpp plugin/failure_injection_test.cpp plugin/cli_hostile_names_test.cpp
  plugin/cli_hostile_input_test.cpp plugin/property_test.cpp plugin/run_scenario_forms_test.cpp
  plugin/run_classes_test.cpp plugin/run_electric_test.cpp)
target_link_libraries(cli_tests PRIVATE lab2road_coupling ZLIB::ZLIB GTest::gtest_main)
add_dependencies(cli_tests lab2road)
target_compile_definitions(cli_tests PRIVATE
  LAB2ROAD_BINARY="$<TARGET_FILE:lab2road>"
  LAB2ROAD_DATA_DIR="${LAB2ROAD_DATA_DIR}"
  LAB2ROAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "SUMO_HOME=${LAB2ROAD_TEST_SUMO_HOME}")

# The SUMO-free parts of the coupling.
add_executable(coupling_tests plugin/accounting_test.cpp plugin/fleet_test.cpp plugin/study_test.cpp plugin/process_test.cpp
  plugin/network_geometry_test.cpp plugin/sumo_config_test.cpp plugin/speed_limits_test.cpp
  plugin/run_outputs_test.cpp plugin/xml_input_test.cpp plugin/fleet_run_test.cpp plugin/replay_test.cpp)
target_link_libraries(coupling_tests PRIVATE lab2road_coupling ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(coupling_tests PRIVATE LAB2ROAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(coupling_tests DISCOVERY_TIMEOUT 60)

# The plotting script of `validate --report`, on a synthetic report directory.
add_test(NAME PlotValidation.Script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_validation_test.py)
add_test(NAME PlotDiagnosis.Script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_diagnosis_test.py)
# scripts/bench-epa's hybrid specs and its --markdown output (this one runs the real lab2road).
add_test(NAME BenchEpa.HybridSpecsAndMarkdown COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/bench_epa_test.py)
set_tests_properties(BenchEpa.HybridSpecsAndMarkdown PROPERTIES ENVIRONMENT "LAB2ROAD=$<TARGET_FILE:lab2road>")

# The command line's unit-testable parts (the executable itself is tested by running it, above).
add_executable(cli_unit_tests plugin/cli/install_paths_test.cpp ${CMAKE_SOURCE_DIR}/plugin/cli/install_paths.cpp)
target_include_directories(cli_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/plugin)
target_compile_definitions(cli_unit_tests PRIVATE ${LAB2ROAD_INSTALL_PATH_DEFINITIONS})
target_link_libraries(cli_unit_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(cli_unit_tests DISCOVERY_TIMEOUT 60)

# The installed program and library, used from a fresh prefix (scripts/test-install), and a copy of the
# tracked files built with nothing beside it (scripts/test-standalone). Both compile: run alone.
add_test(NAME Install.PrefixExampleAndInstalledCli COMMAND ${CMAKE_SOURCE_DIR}/scripts/test-install ${CMAKE_BINARY_DIR})
add_test(NAME Standalone.CloneWithoutShared COMMAND ${CMAKE_SOURCE_DIR}/scripts/test-standalone)
set_tests_properties(Install.PrefixExampleAndInstalledCli PROPERTIES LABELS install)
set_tests_properties(Standalone.CloneWithoutShared PROPERTIES LABELS standalone)
set_tests_properties(Install.PrefixExampleAndInstalledCli Standalone.CloneWithoutShared PROPERTIES
  RUN_SERIAL TRUE TIMEOUT 900 ENVIRONMENT "SUMO_HOME=${LAB2ROAD_TEST_SUMO_HOME}")

# Labels for scripts/test-sanitizers: after the gtest_discover_tests above, so the tests exist.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/labels.cmake)

# Conventions that a grep can hold (docs/CONTRIBUTING.md): no shell between us and a file name.
add_test(NAME Conventions.NoShellInTheSources COMMAND ${CMAKE_SOURCE_DIR}/tests/conventions/no_shell.sh)
