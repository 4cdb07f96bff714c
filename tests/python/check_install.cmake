# ctest python_install: `cmake --install` of the build tree into a scratch prefix puts the module
# at <prefix>/${PYTHON_DIR}, and Debian's python imports it from there with only PYTHONPATH set
# (the module's $ORIGIN RPATH finds the installed Sinew libraries).
#   cmake -DBUILD_DIR=... -DPREFIX=... -DPYTHON_DIR=... -DPYTHON=... -P check_install.cmake
foreach(var BUILD_DIR PREFIX PYTHON_DIR PYTHON)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_install.cmake: ${var} is not set")
  endif()
endforeach()

file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
  RESULT_VARIABLE result OUTPUT_QUIET ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "python_install: cmake --install failed:\n${errors}")
endif()
file(GLOB modules ${PREFIX}/${PYTHON_DIR}/sinew*.so)
if(NOT modules)
  message(FATAL_ERROR "python_install: no module sinew*.so in ${PREFIX}/${PYTHON_DIR}")
endif()

set(script [=[
import sys, sinew
assert sinew.__file__.startswith(sys.argv[1]), sinew.__file__
model = sinew.Model()
model.AppendBody(sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeRevoluteZ),
                 sinew.Body(1., [0.5, 0., 0.], [0.01, 0.05, 0.05]))
qddot = sinew.forward_dynamics(model, [0.3], [0.], [1.])
print("python_install: %s, qddot %s" % (sinew.__file__, qddot))
]=])
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${PYTHON_DIR} --unset=LD_LIBRARY_PATH
          ${PYTHON} -c "${script}" ${PREFIX}
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "python_install: importing the installed module failed:\n${output}${errors}")
endif()
message(STATUS "${output}python_install: ok")
