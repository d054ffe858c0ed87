# The pipeline's model against the reference simulator: the one place both are
# compiled together, so that an agreement here means two independent
# implementations of the same physics, not one implementation twice.
add_executable(windbob_reference_agreement_test reference_agreement_test.cc)
target_link_libraries(windbob_reference_agreement_test PRIVATE windbob_model windbob_reference GTest::gtest_main)
gtest_discover_tests(windbob_reference_agreement_test DISCOVERY_TIMEOUT 60)
