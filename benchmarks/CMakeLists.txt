add_executable(taskanim_bench bench_main.cpp)
target_link_libraries(taskanim_bench PRIVATE taskanim_planner taskanim_humanik taskanim_anim taskanim_warnings benchmark::benchmark)
target_include_directories(taskanim_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(taskanim_bench PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Single solves for callgrind and the robustness study of the time-optimal parameterization.
add_executable(taskanim_topp_study topp_study.cpp)
target_link_libraries(taskanim_topp_study PRIVATE taskanim_planner taskanim_warnings)
target_include_directories(taskanim_topp_study PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(taskanim_topp_study PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The 2D planner's growth study over arm grid sizes.
add_executable(taskanim_plan2d_study plan2d_study.cpp)
target_link_libraries(taskanim_plan2d_study PRIVATE taskanim_planner taskanim_warnings)
target_include_directories(taskanim_plan2d_study PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(taskanim_plan2d_study PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The 3D planner's examples over seeds (and, with OMPL installed, its transits against OMPL's
# RRTConnect with the same collision checker).
add_executable(taskanim_plan3d_study plan3d_study.cpp)
target_link_libraries(taskanim_plan3d_study PRIVATE taskanim_humanik taskanim_planner taskanim_warnings)
target_include_directories(taskanim_plan3d_study PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(taskanim_plan3d_study PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# libompl itself only: its CMake file also names Boost's development links, which a machine
# with only OMPL's runtime dependencies does not have.
find_path(OMPL_HEADERS ompl/geometric/SimpleSetup.h PATH_SUFFIXES ompl-1.6 ompl-1.5 ompl)
find_library(OMPL_LIB ompl)
if(OMPL_HEADERS AND OMPL_LIB)
  add_executable(taskanim_transit_vs_ompl transit_vs_ompl.cpp)
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(taskanim_transit_vs_ompl PRIVATE taskanim_planner ${OMPL_LIB} nlohmann_json::nlohmann_json)
  target_include_directories(taskanim_transit_vs_ompl PRIVATE ${PROJECT_SOURCE_DIR} ${OMPL_HEADERS})
  target_compile_definitions(taskanim_transit_vs_ompl PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "OMPL not found: taskanim_transit_vs_ompl is not built (Debian libompl-dev)")
endif()
