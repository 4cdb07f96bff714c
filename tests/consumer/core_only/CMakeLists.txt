# A user project that links only Sinew::core, configured by run-consumer-tests in a view where
# urdfdom's and NLopt's CMake packages cannot be found (CMAKE_IGNORE_PATH): Sinew::core must not
# need them, also when the add-ons were built.
cmake_minimum_required(VERSION 3.25)
project(sinew_core_only_consumer LANGUAGES CXX)

# The view really hides the private dependencies of the add-ons.
find_package(urdfdom QUIET)
find_package(NLopt CONFIG QUIET)
if(urdfdom_FOUND OR NLopt_FOUND)
  message(FATAL_ERROR "this view should hide urdfdom and NLopt, but found "
                      "urdfdom='${urdfdom_DIR}' NLopt='${NLopt_DIR}'")
endif()

find_package(Sinew 0.1 CONFIG REQUIRED)
message(STATUS "core-only consumer: Sinew ${Sinew_VERSION} from ${Sinew_DIR}")
foreach(target urdfdom::urdfdom_model NLopt::nlopt)
  if(TARGET ${target})
    message(FATAL_ERROR "find_package(Sinew) for Sinew::core defined ${target}")
  endif()
endforeach()

add_executable(sinew-core-only core_only.cc)
target_link_libraries(sinew-core-only PRIVATE Sinew::core)
target_compile_options(sinew-core-only PRIVATE -Wall -Wextra -Wpedantic -Werror)
