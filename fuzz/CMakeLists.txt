# libFuzzer targets for every input-file reader (run by scripts/fuzz.sh, which configures this
# folder on its own into build-fuzz/ with clang-14). Only the sources the readers need are
# compiled, with AddressSanitizer + UndefinedBehaviorSanitizer + the fuzzer instrumentation.
cmake_minimum_required(VERSION 3.22)
project(tamp_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (scripts/fuzz.sh sets CXX=clang++-14)")
endif()

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g -O1)
add_link_options(-fsanitize=address,undefined)

add_library(reader_common STATIC ${ROOT}/common/src/text_file.cpp ${ROOT}/common/src/memory_usage.cpp)
target_include_directories(reader_common PUBLIC ${ROOT}/common/include)

file(GLOB pddl_sources ${ROOT}/baseline_pddl/src/*.cpp ${ROOT}/baseline_pddl/src/heuristics/*.cpp
     ${ROOT}/baseline_pddl/src/search/*.cpp)
add_library(reader_pddl STATIC ${pddl_sources})
target_include_directories(reader_pddl PUBLIC ${ROOT}/baseline_pddl/include)
target_link_libraries(reader_pddl PUBLIC reader_common)

file(GLOB idan_sources ${ROOT}/idan/src/*.cpp)
add_library(reader_idan STATIC ${idan_sources})
target_include_directories(reader_idan PUBLIC ${ROOT}/idan/include)
target_link_libraries(reader_idan PUBLIC reader_common yaml-cpp)

add_library(reader_scene STATIC ${ROOT}/geometry/src/scene/scene_json.cpp
            ${ROOT}/geometry/src/scene/scene.cpp ${ROOT}/geometry/src/shape.cpp)
target_include_directories(reader_scene PUBLIC ${ROOT}/geometry/include)
target_link_libraries(reader_scene PUBLIC reader_common Eigen3::Eigen nlohmann_json::nlohmann_json)

foreach(target pddl yaml_spec legacy scene_json)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_pddl PRIVATE reader_pddl)
target_link_libraries(fuzz_yaml_spec PRIVATE reader_idan)
target_link_libraries(fuzz_legacy PRIVATE reader_idan)
target_link_libraries(fuzz_scene_json PRIVATE reader_scene)
target_compile_definitions(fuzz_legacy PRIVATE
  TAMP_FUZZ_LEGACY_FOLDER="${ROOT}/tests/idan/data/legacy")
