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
