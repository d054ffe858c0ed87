# The common options and exit statuses of the stage executables, checked on a
# store of the report tests' synthetic campaign (runs free, t20, t40, t60).
set(store ${CMAKE_CURRENT_BINARY_DIR}/stage_contract.sqlite)
add_test(NAME windbob_stage_contract_store
  COMMAND sh -c "rm -f '${store}' && exec '$<TARGET_FILE:windbob_reports_test_store>' '${store}'")
set_tests_properties(windbob_stage_contract_store PROPERTIES FIXTURES_SETUP stage_contract_store)
add_test(NAME windbob_stage_options
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_stage_options.sh ${WINDBOB_STAGE_BIN_DIR} ${store})
set_tests_properties(windbob_stage_options PROPERTIES FIXTURES_REQUIRED stage_contract_store)
