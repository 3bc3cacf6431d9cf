# Narrow phase: convex clipping and exact integration on the clipped polytopes.
target_sources(fsci_transfer PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/clipping.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/quadrature.cpp)

fsci_transfer_test(fsci-geometry-clipping-test
  tests/test_clipping.cpp)
fsci_transfer_test(fsci-geometry-quadrature-test
  tests/test_quadrature.cpp)
# CGAL's exact constructions as the oracle of the double precision clipping.
fsci_transfer_test(fsci-geometry-oracle-test
  tests/test_clipping_oracle.cpp)
if(TARGET fsci-geometry-oracle-test)
  target_link_libraries(fsci-geometry-oracle-test PRIVATE CGAL::CGAL)
endif()

if(FSCI_BUILD_BENCHMARKS)
  # Prints the cost of one tetrahedron/hexahedron clip plus moments.
  add_executable(fsci-geometry-bench bench_clipping.cpp)
  target_link_libraries(fsci-geometry-bench PRIVATE fsci::transfer)
endif()
