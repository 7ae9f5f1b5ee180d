tamp_add_test(test_geometry_robot SOURCES test_robot_model.cpp LIBS tamp::geometry)
