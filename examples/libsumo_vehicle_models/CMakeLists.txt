# A standalone user of an installed lab2road: a libsumo loop that gives every SUMO vehicle our CO2 model.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<lab2road prefix> && cmake --build build
#   build/libsumo_vehicle_models <prefix>/share/lab2road/scenarios/hilly_town/hilly_town.sumocfg \
#       <prefix>/share/lab2road/calibrations/camry_2018_xle.vehicle.json 300
cmake_minimum_required(VERSION 3.22)
project(libsumo_vehicle_models LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(lab2road REQUIRED)  # lab2road::model, lab2road_SHARE_DIR
find_package(SUMO REQUIRED)      # SUMO::libsumocpp (Debian: sumo, sumo-tools)

add_executable(libsumo_vehicle_models main.cpp)
target_link_libraries(libsumo_vehicle_models PRIVATE lab2road::model SUMO::libsumocpp)
