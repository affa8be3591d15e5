# taskanim_humanik: the seated human figure's arm IK, hands and swivel chair (docs/humanik.md).
file(GLOB TASKANIM_HUMANIK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(taskanim_humanik ${TASKANIM_HUMANIK_SOURCES})
add_library(TaskAnim::humanik ALIAS taskanim_humanik)
target_include_directories(taskanim_humanik PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(taskanim_humanik PUBLIC taskanim_planner PRIVATE taskanim_warnings)
