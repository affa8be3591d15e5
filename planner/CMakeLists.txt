# taskanim_planner: models, IK, collision, dynamics, workcell scenes, planners, timing.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
file(GLOB_RECURSE TASKANIM_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(taskanim_planner ${TASKANIM_PLANNER_SOURCES})
add_library(TaskAnim::planner ALIAS taskanim_planner)
target_include_directories(taskanim_planner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(taskanim_planner
  PUBLIC Eigen3::Eigen
  PUBLIC yaml-cpp
  PRIVATE taskanim_warnings fcl assimp::assimp SimTKsimbody SimTKmath SimTKcommon
          urdfdom::urdfdom_model PkgConfig::CONSOLE_BRIDGE nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(taskanim_planner PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
