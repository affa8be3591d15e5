add_executable(taskanim_bench bench_main.cpp)
target_link_libraries(taskanim_bench PRIVATE taskanim_planner taskanim_anim taskanim_warnings benchmark::benchmark)
target_include_directories(taskanim_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(taskanim_bench PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
