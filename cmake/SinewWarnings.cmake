# Warnings as errors on the project's own targets only (never on consumers). A parent project
# that adds Sinew with add_subdirectory may use another compiler with other warnings, so
# there they are warnings only unless it asks for errors.
option(SINEW_WARNINGS_AS_ERRORS "Build Sinew's own targets with -Werror" ${PROJECT_IS_TOP_LEVEL})
function(sinew_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(SINEW_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A library of the project: alias Sinew::<component>, output name, version,
# public include directory (build and install trees), warnings.
function(sinew_add_component target component)
  add_library(${target} ${ARGN})
  add_library(Sinew::${component} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  sinew_target_warnings(${target})
endfunction()
