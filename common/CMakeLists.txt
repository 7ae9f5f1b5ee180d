# tamp::common — the few services every module needs the same way: reading an input file
# (bounded, regular files only) and running a helper program without a shell.
add_library(tamp_common
  src/text_file.cpp
  src/process.cpp
)
add_library(tamp::common ALIAS tamp_common)
target_include_directories(tamp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tamp_common PRIVATE tamp_warnings)
