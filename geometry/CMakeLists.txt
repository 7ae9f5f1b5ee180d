# tamp_geometry: the shared geometric backend (robots, scenes, collision, motion planning).
add_library(tamp_geometry
  src/shape.cpp
  src/robot/robot_model.cpp
  src/robot/kinematic_chain.cpp
  src/robot/robot_library.cpp
  src/scene/scene.cpp
  src/scene/scene_json.cpp
  src/scene/table_scene_generator.cpp
  src/collision/collision_world.cpp
  src/collision/collision_backend.cpp
  src/collision/detail/collision_layout.cpp
  src/collision/fcl/fcl_collision_checker.cpp
  src/collision/bullet/bullet_collision_checker.cpp
  src/planning/motion_planner.cpp
  src/planning/grasp_generator.cpp
  src/planning/obstacle_identification.cpp
  src/planning/arm_obstruction.cpp
  src/simulation/simulator.cpp
  src/simulation/scene_perception.cpp
  src/planning/planning_context.cpp
  src/planning/seed_stream.cpp
  src/planning/plan_attempts.cpp
  src/planning/agent_contacts.cpp
  src/skills/pick.cpp
  src/skills/free_grasp_angles.cpp
  src/skills/place.cpp
  src/skills/store.cpp
  src/skills/retreat.cpp
  src/skills/right_box.cpp
  src/skills/lift_clear.cpp
  src/skills/push_by_sweep.cpp
  src/skills/hand_over.cpp
  src/skills/base_navigation.cpp
  src/simulation/action_executor.cpp
)
add_library(tamp::geometry ALIAS tamp_geometry)
target_include_directories(tamp_geometry
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tamp_geometry
  PUBLIC Eigen3::Eigen tamp::common
  PRIVATE tamp::kdl urdfdom::urdfdom_model fcl tamp::bullet tamp::ompl nlohmann_json::nlohmann_json tamp_warnings)
if(TAMP_SANITIZE)
  # Under -fsanitize=address Eigen switches to its own aligned malloc (it no longer trusts glibc's),
  # while liborocos-kdl was built with plain malloc; KDL's IK solver allocates Eigen matrices that
  # our inlined Eigen code then frees: a false heap-buffer-overflow. Keep one allocator.
  target_compile_definitions(tamp_geometry PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
