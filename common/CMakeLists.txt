# tamp::common — the few services every module needs the same way: reading an input file
# (bounded, regular files only), running a helper program without a shell, and finding the
# domain files (data_dir.h), and the process's resident memory (memory_usage.h).
add_library(tamp_common
  src/text_file.cpp
  src/process.cpp
  src/data_dir.cpp
  src/memory_usage.cpp
)
add_library(tamp::common ALIAS tamp_common)
target_include_directories(tamp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tamp_common PRIVATE tamp_warnings)
# The source tree's domains/: the last place domainsDir() looks (a binary in its build folder).
set_source_files_properties(src/data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS "TAMP_DOMAINS_DIR=\"${TAMP_DOMAINS_DIR}\"")
