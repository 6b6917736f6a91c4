# Doxygen API reference and user manual: `cmake --build build --target doc`.
# The ctest test `doc_warnings` fails on any doxygen warning.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(PCP_DOC_OUTPUT "${PROJECT_BINARY_DIR}/doc")
  set(PCP_DOC_WARN_LOG "${PCP_DOC_OUTPUT}/doxygen_warnings.log")
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PCP_DOC_OUTPUT}
    COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Building the API reference in ${PCP_DOC_OUTPUT}/html")
  if(BUILD_TESTING)
    add_test(NAME doc_warnings
      COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${PROJECT_BINARY_DIR}/Doxyfile
              -DOUT=${PCP_DOC_OUTPUT} -DLOG=${PCP_DOC_WARN_LOG} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doxygen.cmake
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
elseif(BUILD_TESTING)
  message(WARNING "doxygen not found: the doc target and the doc_warnings test are not available")
endif()
