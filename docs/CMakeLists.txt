# Documentation: the API reference (Doxygen) and a check of the conventions page.
#
# `cmake --build <build> --target docs` writes <build>/docs/html/index.html from
# the public headers and the pages in docs/. Any Doxygen warning (undocumented
# public item, unknown command, wrong @param name, unresolved reference, ...)
# fails the target, and the ctest test docs_build runs the target so that CI
# catches it.

# Every convention stated in conventions.md, checked against the library.
if(BUILD_TESTING)
  add_executable(docs_conventions_check conventions_check.cc)
  target_link_libraries(docs_conventions_check PRIVATE Sinew::core)
  sinew_target_warnings(docs_conventions_check)
  add_test(NAME docs_conventions COMMAND docs_conventions_check)
  set_tests_properties(docs_conventions PROPERTIES PASS_REGULAR_EXPRESSION "conventions: ok")
endif()

find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND PROJECT_IS_TOP_LEVEL AND NOT SINEW_SANITIZE AND NOT SINEW_FUZZ)
  set(_sinew_docs_default ON)
else()
  # The sanitizer and fuzzing builds exist to run code, and a parent project that
  # adds Sinew with add_subdirectory may have a docs target of its own.
  set(_sinew_docs_default OFF)
endif()
option(SINEW_BUILD_DOCS "Provide the docs target (Doxygen API reference)" ${_sinew_docs_default})
if(NOT SINEW_BUILD_DOCS)
  return()
endif()
if(NOT DOXYGEN_FOUND)
  message(FATAL_ERROR "SINEW_BUILD_DOCS is ON but doxygen was not found (Debian package doxygen)")
endif()

configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

# Not part of ALL: the reference is built on request (and by the docs_build test).
add_custom_target(docs
  # A fresh tree each time, so pages of removed classes do not linger.
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/html
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Doxygen: API reference in ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  VERBATIM)

if(BUILD_TESTING)
  add_test(NAME docs_build COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target docs)
  set_tests_properties(docs_build PROPERTIES LABELS docs TIMEOUT 600)
endif()
