# All third-party packages, found once (facts in ../shared/BUILD.md).
# Variable-only packages are wrapped in INTERFACE IMPORTED targets so that their headers are
# SYSTEM includes and our -Wall -Wextra -Wpedantic stay about our own code.
function(tamp_wrap_package target include_dirs libraries)
  add_library(${target} INTERFACE IMPORTED GLOBAL)
  target_include_directories(${target} SYSTEM INTERFACE ${include_dirs})
  target_link_libraries(${target} INTERFACE ${libraries})
endfunction()

find_package(yaml-cpp REQUIRED)               # yaml-cpp
find_package(nlohmann_json REQUIRED)          # nlohmann_json::nlohmann_json
find_package(CLI11 REQUIRED)                  # CLI11::CLI11
find_package(Eigen3 3.4 REQUIRED NO_MODULE)   # Eigen3::Eigen

# Geometry stack: OMPL, FCL, Bullet (module mode: its CONFIG file is broken on Debian), KDL, urdfdom.
find_package(ompl QUIET)
if(ompl_FOUND OR OMPL_FOUND)
  # Debian's omplConfig lists /usr/lib/.../libboost_{serialization,filesystem,system}.so, which
  # only exist with the libboost-*-dev packages that libompl-dev does not pull in. libompl.so
  # already names the boost runtime libraries it needs, so drop listed files that are missing.
  set(_tamp_ompl_libs "")
  foreach(_lib IN LISTS OMPL_LIBRARIES)
    if(IS_ABSOLUTE "${_lib}" AND NOT EXISTS "${_lib}")
      continue()
    endif()
    list(APPEND _tamp_ompl_libs "${_lib}")
  endforeach()
  tamp_wrap_package(tamp::ompl "${OMPL_INCLUDE_DIRS}" "${_tamp_ompl_libs}")
endif()
find_package(fcl QUIET)                       # target fcl
find_package(Bullet QUIET)
if(BULLET_FOUND)
  tamp_wrap_package(tamp::bullet "${BULLET_INCLUDE_DIRS}" "${BULLET_LIBRARIES}")
endif()
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  tamp_wrap_package(tamp::kdl "${orocos_kdl_INCLUDE_DIRS}" "${orocos_kdl_LIBRARIES}")
endif()
find_package(urdfdom QUIET)                   # urdfdom::urdfdom_model

if(TAMP_BUILD_TESTS)
  find_package(GTest REQUIRED)                # GTest::gtest_main
endif()
if(TAMP_BUILD_BENCH)
  find_package(benchmark REQUIRED)            # benchmark::benchmark
endif()

# Graphviz renders DOT to SVG when installed; the code never requires it.
find_program(TAMP_DOT_EXECUTABLE dot)
