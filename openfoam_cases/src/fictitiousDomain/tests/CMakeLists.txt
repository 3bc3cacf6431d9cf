# The OpenFOAM-free half of the fictitious-domain fvOptions
# (fictitious_domain_body.cpp, which wmake also compiles into
# libfictitiousDomain.so) tested on its own with gtest.
add_executable(fsci-fictitious-domain-body-test
  ${CMAKE_CURRENT_SOURCE_DIR}/../fictitious_domain_body.cpp
  fictitious_domain_body_test.cpp)
target_include_directories(fsci-fictitious-domain-body-test PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fsci-fictitious-domain-body-test PRIVATE
  fsci::transfer GTest::gtest_main)
target_compile_options(fsci-fictitious-domain-body-test PRIVATE -Wall -Wextra)
gtest_discover_tests(fsci-fictitious-domain-body-test DISCOVERY_TIMEOUT 60)
