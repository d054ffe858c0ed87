# The install rules (cmake/packaging.cmake) give a prefix whose windbob runs its
# own stages with nothing of the build tree on PATH. scripts/package.sh checks
# more, and the .deb.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME windbob_install
  COMMAND sh -c "rm -rf '${prefix}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${prefix}' >/dev/null && cd / && out=$(PATH=/usr/bin:/bin '${prefix}/bin/windbob' decode --help) && echo \"$out\" | grep -q '${prefix}/bin/windbob-decode' && PATH=/usr/bin:/bin '${prefix}/bin/windbob-synth' --help >/dev/null && test -f '${prefix}/share/windbob/schema/001_core.sql' && test -f '${prefix}/share/doc/windbob/README.md'")
