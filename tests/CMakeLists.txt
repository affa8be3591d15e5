include(GoogleTest)
# GLPK: the independent LP solver the time-optimal parameterization is checked against.
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
file(GLOB_RECURSE TASKANIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(taskanim_tests ${TASKANIM_TEST_SOURCES})
target_link_libraries(taskanim_tests PRIVATE taskanim_planner taskanim_humanik taskanim_anim taskanim_warnings GTest::gtest GTest::gtest_main
                                             PkgConfig::FFMPEG ${GLPK_LIBRARY})
target_include_directories(taskanim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${GLPK_INCLUDE_DIR})
target_compile_definitions(taskanim_tests PRIVATE TASKANIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  TASKANIM_BINARY="${PROJECT_BINARY_DIR}/taskanim")
if(TARGET taskanim)
  add_dependencies(taskanim_tests taskanim)
endif()
gtest_discover_tests(taskanim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
