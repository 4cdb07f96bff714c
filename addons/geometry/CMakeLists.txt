# Sinew::geometry — C2 quintic Bezier curves (RBDL's geometry add-on).
sinew_add_component(sinew_geometry geometry
  src/SegmentedQuinticBezierToolkit.cc src/SmoothSegmentedFunction.cc)
target_link_libraries(sinew_geometry PUBLIC Sinew::core)
sinew_install_component(sinew_geometry geometry DESCRIPTION "Sinew C2 quintic Bezier curves (RBDL geometry add-on)")
