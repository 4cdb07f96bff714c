# Sinew::muscle — Millard 2016 torque muscles and their curves (RBDL's muscle add-on).
sinew_add_component(sinew_muscle muscle
  src/TorqueMuscleFunctionFactory.cc src/Millard2016TorqueMuscle.cc src/MuscleFunctionFactory.cc
  src/csvtools.cc)
target_link_libraries(sinew_muscle PUBLIC Sinew::geometry)

# Subject fitting with NLopt (private dependency), RBDL's RBDL_BUILD_ADDON_MUSCLE_FITTING.
if(SINEW_MUSCLE_FITTING)
  target_sources(sinew_muscle PRIVATE src/TorqueMuscleFittingToolkit.cc)
  sinew_link_package(sinew_muscle PRIVATE NLopt::nlopt FIND "NLopt CONFIG" PKG_CONFIG nlopt)
endif()

add_executable(mtg-curves tools/mtg_curves.cc)
target_link_libraries(mtg-curves PRIVATE Sinew::muscle sinew_cli)
sinew_target_warnings(mtg-curves)
sinew_install_component(sinew_muscle muscle DESCRIPTION "Sinew Millard 2016 torque muscles (RBDL muscle add-on)"
  TOOLS mtg-curves)
