tamp_add_test(test_domains
  SOURCES
    test_clutter_instance.cpp
    test_clutter_idan.cpp
    test_clutter_pddl.cpp
  LIBS tamp::domains)
