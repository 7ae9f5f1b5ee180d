tamp_add_test(test_common SOURCES test_text_file.cpp test_process.cpp LIBS tamp::common)
