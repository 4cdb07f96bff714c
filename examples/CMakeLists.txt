# Small programs that show the library, the optimal-control module and the lift study.
add_subdirectory(double_pendulum)
add_subdirectory(ocp)
if(SINEW_BUILD_ADDON_MUSCLE)
  add_subdirectory(lift)
endif()
