# The optimal-control module (header-only so far: the RKF45 integrator).
add_library(sinew_ocp INTERFACE)
target_include_directories(sinew_ocp INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sinew_ocp INTERFACE Sinew::core)
