# Sinew::core — spatial algebra, joints, model, kinematics and dynamics. Depends only on Eigen.
configure_file(include/rbdl/rbdl_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/rbdl/rbdl_config.h)

add_library(sinew_core
  src/rbdl_version.cc
  src/Logging.cc
  src/rbdl_mathutils.cc
  src/Body.cc
  src/Joint.cc
  src/Model.cc
  src/algorithms_double.cc
  src/instruction_set.cc
  src/Kinematics.cc
  src/Dynamics.cc
  src/Derivatives.cc
  src/rbdl_utils.cc
  src/Constraint.cc
  src/Constraint_Contact.cc
  src/Constraint_Loop.cc
  src/Constraints.cc
)
add_library(Sinew::core ALIAS sinew_core)
set_target_properties(sinew_core PROPERTIES OUTPUT_NAME sinew EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(sinew_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
sinew_link_package(sinew_core PUBLIC Eigen3::Eigen FIND "Eigen3 3.4 NO_MODULE" PKG_CONFIG "eigen3 >= 3.4")
target_compile_features(sinew_core PUBLIC cxx_std_17)
sinew_target_warnings(sinew_core)
sinew_install_component(sinew_core core DESCRIPTION "Sinew rigid-body dynamics (RBDL 3.3 compatible)"
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
