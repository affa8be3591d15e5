# The command-line front end. (taskanim_anim, the rendering library, arrives with the renderer.)
add_executable(taskanim cli/main.cpp cli/commands.cpp)
target_link_libraries(taskanim PRIVATE taskanim_planner taskanim_warnings)
set_target_properties(taskanim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
