tamp_add_test(test_geometry_robot SOURCES test_robot_model.cpp LIBS tamp::geometry)
tamp_add_test(test_geometry_scene SOURCES test_scene.cpp LIBS tamp::geometry)
tamp_add_test(test_geometry_collision SOURCES test_collision.cpp LIBS tamp::geometry)
tamp_add_test(test_geometry_planning SOURCES test_motion_planner.cpp test_grasp_generator.cpp test_obstacle_identification.cpp LIBS tamp::geometry)
