# The install rules (cmake/packaging.cmake) give a prefix whose windbob runs
# every stage it lists from the prefix alone; a stage missing from the install
# list fails here. scripts/package.sh checks more, and the .deb.
add_test(NAME windbob_install
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/prefix)
