# The schema SQL is embedded into the library; editing or adding a schema file
# rebuilds it.
file(GLOB schema_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schema/[0-9][0-9][0-9]_*.sql)
set(schema_cc ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cc)
add_custom_command(
  OUTPUT ${schema_cc}
  COMMAND ${CMAKE_COMMAND} -DSCHEMA_DIR=${PROJECT_SOURCE_DIR}/schema -DOUT=${schema_cc}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schema.cmake
  DEPENDS ${schema_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_schema.cmake
  COMMENT "Embedding schema/*.sql")

# Every .cc here except tests is part of the store: one file per concept.
file(GLOB store_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER store_sources EXCLUDE REGEX "_test\\.cc$")
add_library(windbob_store ${store_sources} ${schema_cc})
target_include_directories(windbob_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_store PUBLIC windbob_core SQLite::SQLite3 nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

file(GLOB store_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(windbob_store_test ${store_tests})
target_link_libraries(windbob_store_test PRIVATE windbob_store GTest::gtest_main)
gtest_discover_tests(windbob_store_test DISCOVERY_TIMEOUT 60)
