# A user project of Sinew, built by run-consumer-tests against an install, a build tree
# (Sinew_DIR=<build dir>), or the sources (-DSINEW_CONSUMER_SOURCE_DIR=<sinew> for
# add_subdirectory). It needs the urdfreader and muscle components.
cmake_minimum_required(VERSION 3.25)
project(sinew_consumer LANGUAGES CXX)

set(SINEW_CONSUMER_SOURCE_DIR "" CACHE PATH "Sinew sources for add_subdirectory (empty: find_package)")
# Extra components and the version asked for, to check the errors of SinewConfig.cmake.
set(SINEW_CONSUMER_EXTRA_COMPONENTS "" CACHE STRING "Components requested besides urdfreader, muscle")
set(SINEW_CONSUMER_VERSION 0.1 CACHE STRING "Sinew version requested from find_package")

if(SINEW_CONSUMER_SOURCE_DIR)
  add_subdirectory(${SINEW_CONSUMER_SOURCE_DIR} sinew)
  # Sinew as a subproject builds only its libraries: no tests, examples or benchmarks.
  foreach(target test_core_math double-pendulum sinew-bench-core)
    if(TARGET ${target})
      message(FATAL_ERROR "add_subdirectory(sinew) defined Sinew's target ${target}")
    endif()
  endforeach()
  message(STATUS "consumer: Sinew from add_subdirectory(${SINEW_CONSUMER_SOURCE_DIR})")
else()
  find_package(Sinew ${SINEW_CONSUMER_VERSION} CONFIG REQUIRED
               COMPONENTS urdfreader muscle ${SINEW_CONSUMER_EXTRA_COMPONENTS})
  message(STATUS "consumer: Sinew ${Sinew_VERSION} from ${Sinew_DIR}")
endif()

add_executable(sinew-consumer consumer.cc)
target_link_libraries(sinew-consumer PRIVATE Sinew::core Sinew::urdfreader Sinew::muscle)
# Sinew's public headers must compile cleanly in user code with strict warnings.
target_compile_options(sinew-consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
set_target_properties(sinew-consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# The RBDL 3.3-style programs of Sinew's test suite, one per group of RBDL headers, built as a
# user's RBDL program is: against the package's targets and headers only.
foreach(program core/rbdl_compat_program urdfreader/rbdl_compat_urdfreader
                geometry/rbdl_compat_geometry muscle/rbdl_compat_muscle)
  get_filename_component(name ${program} NAME)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/../${program}.cc)
  target_link_libraries(${name} PRIVATE Sinew::core Sinew::urdfreader Sinew::muscle)
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
endforeach()
# One program per RBDL header, each including only that header (tests/compat_headers).
include(${CMAKE_CURRENT_SOURCE_DIR}/../compat_headers/programs.cmake)
foreach(program ${SINEW_COMPAT_HEADER_CORE} ${SINEW_COMPAT_HEADER_ADDONS})
  add_executable(rbdl_header_${program} ${CMAKE_CURRENT_SOURCE_DIR}/../compat_headers/${program}.cc)
  target_link_libraries(rbdl_header_${program} PRIVATE Sinew::core Sinew::muscle)
  set_target_properties(rbdl_header_${program} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
endforeach()
# The consumer's own install rule: the add_subdirectory test checks it installs nothing of Sinew.
install(TARGETS sinew-consumer RUNTIME DESTINATION bin)
