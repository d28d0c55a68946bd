cmake_minimum_required(VERSION 3.22)
project(lab2road VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the libraries go into the SUMO controller module too
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LAB2ROAD_WERROR "Treat warnings as errors (CI)" OFF)
option(LAB2ROAD_BUILD_TESTS "Build the tests" ON)
option(LAB2ROAD_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(LAB2ROAD_WERROR)
  add_compile_options(-Werror)
endif()

# ASan + UBSan for the whole tree (scripts/test-sanitizers): every finding stops the program. With
# LAB2ROAD_FUZZ too (clang), one tree serves both: the tests link the sanitizers, the fuzz targets
# libFuzzer as well (the sanitizer runtime gives the coverage hooks to the tests). The build type's
# optimisation is kept (scripts/instrumented-build: RelWithDebInfo, -O2 -g).
option(LAB2ROAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (tests/fuzz, scripts/fuzz): clang only; implies the sanitizers.
option(LAB2ROAD_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(LAB2ROAD_SANITIZE OR LAB2ROAD_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LAB2ROAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LAB2ROAD_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the fuzzer; each target links libFuzzer's main
endif()

# The data (cycles, measured trips) the tests and benchmarks read: data/ of the sources. The program
# itself never compiles a path in: plugin/cli/install_paths.cpp finds it at run time.
set(LAB2ROAD_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
include(cmake/install_layout.cmake)  # the install destinations, before the targets that use them

find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)  # gzipped SUMO inputs (*.net.xml.gz), as SUMO reads them
find_package(Ceres REQUIRED)  # calibration: bounded, robust least squares
find_package(fmt REQUIRED)  # src/io/text_format.hpp: strings of any length (what std::format standardised)
find_package(SUMO REQUIRED)  # no version argument: Debian's package has no SUMOConfigVersion.cmake

# The model library: no SUMO inside.
add_library(lab2road_model
  src/environment.cpp
  src/road_load.cpp
  src/wheels.cpp
  src/drivetrain.cpp
  src/gearbox.cpp
  src/engine.cpp
  src/fuel.cpp
  src/high_load.cpp
  src/thermal.cpp
  src/electrics.cpp
  src/air_conditioning.cpp
  src/battery.cpp
  src/electric_machine.cpp
  src/charger.cpp
  src/electric_drive.cpp
  src/battery_thermal.cpp
  src/cabin_climate.cpp
  src/motor_position.cpp
  src/ecms.cpp
  src/hybrid_step.cpp
  src/generic_hybrid.cpp
  src/charge_balance.cpp
  src/effects.cpp
  src/generic_calibration.cpp
  src/generic_electric.cpp
  src/vehicle_model.cpp
  src/simulation.cpp
  src/key_off.cpp
  src/signal_quality.cpp
  src/validation.cpp
  src/calibration.cpp
  src/calibration/context.cpp
  src/calibration/prepare.cpp
  src/calibration/gears.cpp
  src/calibration/high_load.cpp
  src/calibration/converter.cpp
  src/calibration/electrics.cpp
  src/calibration/thermal.cpp
  src/calibration/willans.cpp
  src/calibration/willans_samples.cpp
  src/calibration/willans_solves.cpp
  src/calibration/willans_totals.cpp
  src/calibration/co2_choices.cpp
  src/calibration/quality.cpp
  src/calibration/hybrid_trace.cpp
  src/calibration/hybrid_battery.cpp
  src/calibration/hybrid_electrics.cpp
  src/calibration/hybrid_guard.cpp
  src/calibration/hybrid_load.cpp
  src/calibration/hybrid_motor.cpp
  src/calibration/hybrid_ecms.cpp
  src/calibration/hybrid_fuel.cpp
  src/calibration/residuals.cpp
  src/diagnosis.cpp
  src/diagnosis/evidence.cpp
  src/diagnosis/locate.cpp
  src/diagnosis/trips.cpp
  src/io/atomic_file.cpp
  src/io/output_text.cpp
  src/io/input_file.cpp
  src/io/json_text.cpp
  src/io/range.cpp
  src/io/cycles.cpp
  src/io/trip_csv.cpp
  src/io/bags_csv.cpp
  src/io/model_json.cpp
  src/io/vehicle_json.cpp
  src/io/vehicle_classes.cpp
)
# The generic class specs (calibrations/generic_<class>.vehicle.json) compiled in, in the order of
# VehicleCategory after the car: one source of truth, and no file to find at run time.
set(LAB2ROAD_GENERIC_CLASSES delivery bus coach truck trailer motorcycle moped)
set(LAB2ROAD_GENERIC_CLASS_SPECS "inline constexpr const char* kGenericClassSpecs[] = {\n")
foreach(class IN LISTS LAB2ROAD_GENERIC_CLASSES)
  set(spec_file "${CMAKE_CURRENT_SOURCE_DIR}/calibrations/generic_${class}.vehicle.json")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${spec_file}")
  file(READ "${spec_file}" spec_text)
  string(APPEND LAB2ROAD_GENERIC_CLASS_SPECS "R\"lab2road_json(${spec_text})lab2road_json\",\n")
endforeach()
string(APPEND LAB2ROAD_GENERIC_CLASS_SPECS "};\n")
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/generic_class_specs.inc"
     CONTENT "${LAB2ROAD_GENERIC_CLASS_SPECS}")
# Installed as include/lab2road/<the path under src/>: its headers include each other so (io/trip.hpp).
target_include_directories(lab2road_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lab2road> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(lab2road_model PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(lab2road_model PUBLIC nlohmann_json::nlohmann_json fmt::fmt PRIVATE Ceres::ceres)
set_target_properties(lab2road_model PROPERTIES EXPORT_NAME model)
add_library(lab2road::model ALIAS lab2road_model)

# The SUMO coupling: accounting, fleet and outputs are SUMO-free; the controller runs libsumo.
add_library(lab2road_coupling
  plugin/accounting.cpp
  plugin/fleet.cpp
  plugin/fleet_run.cpp
  plugin/network_geometry.cpp
  plugin/process.cpp
  plugin/replay.cpp
  plugin/run_outputs.cpp
  plugin/study.cpp
  plugin/speed_limits.cpp
  plugin/sumo_config.cpp
  plugin/xml_input.cpp
)
target_include_directories(lab2road_coupling PUBLIC plugin)
target_link_libraries(lab2road_coupling PUBLIC lab2road_model pugixml::pugixml PRIVATE ZLIB::ZLIB)

# libsumocpp pulls in SUMO's GUI stack (~220 shared libraries, ~0.1 s to load): the controller is a
# module that `lab2road run` loads on demand, so `lab2road cycle` starts in milliseconds.
add_library(lab2road_sumo MODULE plugin/sumo/controller.cpp)
target_link_libraries(lab2road_sumo PRIVATE lab2road_coupling SUMO::libsumocpp)
# The same controller as a TraCI client, for `lab2road gui` (sumo-gui in its own process).
add_library(lab2road_traci MODULE plugin/sumo/controller.cpp)
target_compile_definitions(lab2road_traci PRIVATE LAB2ROAD_TRACI)
target_link_libraries(lab2road_traci PRIVATE lab2road_coupling SUMO::libtracicpp)

# The command-line tool.
add_executable(lab2road
  plugin/cli/main.cpp
  plugin/cli/cycle_command.cpp
  plugin/cli/run_command.cpp
  plugin/cli/replay_command.cpp
  plugin/cli/calibrate_command.cpp
  plugin/cli/validate_command.cpp
  plugin/cli/diagnose_command.cpp
  plugin/cli/study_command.cpp
  plugin/cli/measured_data.cpp
  plugin/cli/install_paths.cpp
)
target_include_directories(lab2road PRIVATE plugin)
target_compile_definitions(lab2road PRIVATE ${LAB2ROAD_INSTALL_PATH_DEFINITIONS})
# `lab2road study` under mpirun/srun: the ranks share the runs (Open MPI from Debian; optional).
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_compile_definitions(lab2road PRIVATE LAB2ROAD_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(lab2road PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(lab2road PRIVATE lab2road_coupling Boost::program_options ${CMAKE_DL_LIBS})
add_dependencies(lab2road lab2road_sumo lab2road_traci)
set(LAB2ROAD_SUMO_HOME "/usr/share/sumo" CACHE PATH "SUMO_HOME when the environment has none")
target_compile_definitions(lab2road PRIVATE LAB2ROAD_VERSION="${PROJECT_VERSION}" LAB2ROAD_SUMO_HOME="${LAB2ROAD_SUMO_HOME}")

include(cmake/install.cmake)  # cmake --install, the CMake package, CPack

if(LAB2ROAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LAB2ROAD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(LAB2ROAD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bare_sumo tests/bench/bare_sumo.cpp)  # the baseline of scripts/bench-sumo
  target_link_libraries(bare_sumo PRIVATE SUMO::libsumocpp)
  add_executable(model_bench tests/bench/step_bench.cpp)
  target_link_libraries(model_bench PRIVATE lab2road_model benchmark::benchmark)
  target_include_directories(model_bench PRIVATE tests/src)  # test_vehicles.hpp: the electric compact
  target_compile_definitions(model_bench PRIVATE
    LAB2ROAD_DATA_DIR="${LAB2ROAD_DATA_DIR}"
    LAB2ROAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # diagnose() on the independent test-data generator: its time per case, and the issue's goals per case.
  add_executable(diagnose_bench tests/bench/diagnose_bench.cpp)
  target_link_libraries(diagnose_bench PRIVATE lab2road_model benchmark::benchmark)
  add_executable(diagnosis_goals tests/bench/diagnosis_goals.cpp)
  target_link_libraries(diagnosis_goals PRIVATE lab2road_model)
  # The base model's own error on the generator's road trips, where it comes from (docs/validation.md).
  add_executable(diagnosis_base_error tests/bench/diagnosis_base_error.cpp)
  target_link_libraries(diagnosis_base_error PRIVATE lab2road_model)
  # Where a hidden high-load effect's gap sits against the model's high_load shape (docs/validation.md).
  add_executable(high_load_gap tests/bench/high_load_gap.cpp)
  target_link_libraries(high_load_gap PRIVATE lab2road_model)
  # A model's fuel against a measured per-second fuel, binned by load, speeds and gear (docs/validation.md).
  add_executable(fuel_gap tests/bench/fuel_gap.cpp)
  target_link_libraries(fuel_gap PRIVATE lab2road_model)
  # What a payload costs an electric car, term by term, in the model and the generator (docs/diagnosis.md).
  add_executable(electric_payload_terms tests/bench/electric_payload_terms.cpp)
  target_link_libraries(electric_payload_terms PRIVATE lab2road_model)
  add_executable(hybrid_base_terms tests/bench/hybrid_base_terms.cpp)  # the hybrid base error, term by term
  target_link_libraries(hybrid_base_terms PRIVATE lab2road_model)
  foreach(target diagnose_bench diagnosis_goals diagnosis_base_error high_load_gap electric_payload_terms
                 hybrid_base_terms)
    target_include_directories(${target} PRIVATE tests/src)
    target_compile_definitions(${target} PRIVATE LAB2ROAD_DATA_DIR="${LAB2ROAD_DATA_DIR}")
  endforeach()
  add_executable(calibrate_bench tests/bench/calibrate_bench.cpp)  # calibrate() on a WLTP test and a UDDS
  target_link_libraries(calibrate_bench PRIVATE lab2road_model benchmark::benchmark)
  target_compile_definitions(calibrate_bench PRIVATE
    LAB2ROAD_DATA_DIR="${LAB2ROAD_DATA_DIR}"
    LAB2ROAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
