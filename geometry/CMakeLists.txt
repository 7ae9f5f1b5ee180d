# tamp_geometry: the shared geometric backend (robots, scenes, collision, motion planning).
add_library(tamp_geometry
  src/shape.cpp
  src/robot/robot_model.cpp
  src/robot/kinematic_chain.cpp
  src/robot/robot_library.cpp
  src/scene/scene.cpp
  src/scene/scene_json.cpp
  src/scene/table_scene_generator.cpp
)
add_library(tamp::geometry ALIAS tamp_geometry)
target_include_directories(tamp_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tamp_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE tamp::kdl urdfdom::urdfdom_model nlohmann_json::nlohmann_json tamp_warnings)
