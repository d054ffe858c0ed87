# What `cmake --install` and the .deb (cpack) ship: every program, the store's
# schema and the manifest's JSON Schema, the documentation. The schema SQL is
# also embedded in the programs (pipeline/store/embed_schema.cmake), so an
# installed windbob needs nothing from share/ to run; it is there to read.
include(GNUInstallDirs)

# `windbob STAGE` runs windbob-STAGE from the same bin/ (stages/windbob/main.cc).
set(WINDBOB_PROGRAMS
  windbob windbob-init windbob-calibrate windbob-decode windbob-track windbob-kinematics windbob-fit windbob-estimate
  windbob-summarize windbob-diagnose windbob-simulate windbob-report windbob-synth)
install(TARGETS ${WINDBOB_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Builds only what is installed (scripts/package.sh), not the tests.
add_custom_target(windbob_programs DEPENDS ${WINDBOB_PROGRAMS})

file(GLOB schema_sql ${PROJECT_SOURCE_DIR}/schema/[0-9][0-9][0-9]_*.sql)
install(FILES ${schema_sql} ${PROJECT_SOURCE_DIR}/schema/manifest.schema.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/windbob/schema)
# README.md links to docs/…, so the folder keeps its place beside it.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md")
install(FILES ${PROJECT_SOURCE_DIR}/reports/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/reports)

set(WINDBOB_PACKAGE_MAINTAINER "windbob developers" CACHE STRING
    "Maintainer field of the .deb (Name <email>)")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME windbob)
set(CPACK_PACKAGE_VENDOR windbob)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "wind speed from videos of a ping-pong ball pendulum")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Turns webcam videos of a ping-pong ball hanging on a string in a blower's air
stream into wind-speed estimates, calibrated models and report figures:
`windbob run MANIFEST` decodes and tracks every video, computes the pendulum's
angles, fits the drag coefficient to the free swing, estimates the wind four
ways, compares it with the anemometer and writes a SQLite store and an HTML
report. windbob-synth makes synthetic campaigns with known truth.")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${WINDBOB_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # Release builds carry symbol tables only; a third of the size
# windbob-report (and so `windbob run`) draws its figures by running gnuplot.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox | gnuplot")
# The shared libraries the programs link (OpenCV, libav*, SQLite, Ceres, …) as
# Debian package dependencies, read from the binaries by dpkg-shlibdeps.
find_program(WINDBOB_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(WINDBOB_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  message(STATUS "dpkg-shlibdeps not found: the .deb will list gnuplot as its only dependency")
endif()
include(CPack)
