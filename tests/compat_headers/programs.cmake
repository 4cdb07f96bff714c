# RBDL 3.3 programs that each include only one RBDL header (rbdl/<name>.h,
# or rbdl/addons/<addon>/<name>.h for <addon>_<name>.cc) and print
# "<header>: ok". Included by tests/CMakeLists.txt and by tests/consumer,
# which builds them against the installed package.
set(SINEW_COMPAT_HEADER_CORE
    rbdl rbdl_config rbdl_eigenmath rbdl_math rbdl_mathutils rbdl_errors rbdl_utils Logging
    Quaternion SpatialAlgebraOperators Body Joint Model Kinematics Dynamics Constraint
    Constraint_Contact Constraint_Loop Constraints)
set(SINEW_COMPAT_HEADER_ADDONS
    geometry_Function geometry_SegmentedQuinticBezierToolkit geometry_SmoothSegmentedFunction
    geometry_geometry muscle_csvtools muscle_MuscleFunctionFactory
    muscle_TorqueMuscleFunctionFactory muscle_Millard2016TorqueMuscle muscle_muscle
    muscle_TorqueMuscleFittingToolkit)

# The header a program checks: sets ${out} to its path under include/.
function(sinew_compat_header_of program out)
  if(program MATCHES "^(geometry|muscle)_(.*)$")
    set(${out} "rbdl/addons/${CMAKE_MATCH_1}/${CMAKE_MATCH_2}.h" PARENT_SCOPE)
  else()
    set(${out} "rbdl/${program}.h" PARENT_SCOPE)
  endif()
endfunction()
