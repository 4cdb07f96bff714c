# The optimal-control module: RKF45, the NLP interface with the Ipopt and
# NLopt SLSQP back ends (both private dependencies), direct multiple shooting.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()

# Sinew::ocp, an optional installed component (headers under include/ocp/).
sinew_add_component(sinew_ocp ocp src/nlp.cc src/multiple_shooting.cc)
target_link_libraries(sinew_ocp PUBLIC Sinew::core)
find_package(Threads REQUIRED)
sinew_link_package(sinew_ocp PRIVATE Threads::Threads FIND "Threads")
if(IPOPT_FOUND)
  target_sources(sinew_ocp PRIVATE src/ipopt_solver.cc)
  target_link_libraries(sinew_ocp PRIVATE PkgConfig::IPOPT)
  # Ipopt's headers are not ours: no warnings-as-errors from them.
  target_include_directories(sinew_ocp SYSTEM PRIVATE ${IPOPT_INCLUDE_DIRS})
else()
  message(STATUS "Sinew: Ipopt not found (coinor-libipopt-dev): the OCP module has no Ipopt back end")
  target_sources(sinew_ocp PRIVATE src/missing_ipopt.cc)
endif()
if(NLopt_FOUND)
  target_sources(sinew_ocp PRIVATE src/slsqp_solver.cc)
  sinew_link_package(sinew_ocp PRIVATE NLopt::nlopt FIND "NLopt CONFIG" PKG_CONFIG nlopt)
else()
  message(STATUS "Sinew: NLopt not found (libnlopt-dev): the OCP module has no SLSQP back end")
  target_sources(sinew_ocp PRIVATE src/missing_slsqp.cc)
endif()
# A static Sinew::ocp would need Ipopt's pkg-config target in the consumer's
# SinewConfig.cmake, which it cannot recreate: only shared builds install it.
if(BUILD_SHARED_LIBS)
  sinew_install_component(sinew_ocp ocp DESCRIPTION "Sinew optimal control: RKF45, NLP (Ipopt, NLopt SLSQP), multiple shooting")
else()
  set_target_properties(sinew_ocp PROPERTIES POSITION_INDEPENDENT_CODE ON)
  message(STATUS "Sinew: static build: Sinew::ocp is built but not installed")
endif()
