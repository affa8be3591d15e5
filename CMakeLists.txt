cmake_minimum_required(VERSION 3.22)
project(TaskAnim VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Simbody 3.7's headers do not compile as C++20 with g++ 12; the whole project is C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_TESTING "Build the GoogleTest suite" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark target" OFF)
option(TASKANIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(Simbody REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CONSOLE_BRIDGE REQUIRED IMPORTED_TARGET console_bridge)

add_library(taskanim_warnings INTERFACE)
target_compile_options(taskanim_warnings INTERFACE -Wall -Wextra)
if(TASKANIM_SANITIZE)
  target_compile_options(taskanim_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(taskanim_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(planner)
add_subdirectory(humanik)
if(EXISTS ${PROJECT_SOURCE_DIR}/anim/cli/main.cpp)
  add_subdirectory(anim)
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
