# fsci-dealii-coupling-bench: deal.II 9.4's NonMatching coupling on the
# benchmark meshes. The only target of fsci that links deal.II so far; all of
# deal.II's setup is confined to this directory and this target.
find_package(deal.II 9.4 REQUIRED QUIET
  HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II
        /usr/lib/x86_64-linux-gnu/cmake/deal.II)
message(STATUS "deal.II ${DEAL_II_PACKAGE_VERSION} for the coupling benchmark")

add_executable(fsci-dealii-coupling-bench dealii_coupling_bench.cpp)
# An explicit flavour: deal.II's macro otherwise derives it from
# CMAKE_BUILD_TYPE and stops on anything but Debug or Release.
deal_ii_setup_target(fsci-dealii-coupling-bench RELEASE)
# The plain signature: deal_ii_setup_target already used it on this target.
target_link_libraries(fsci-dealii-coupling-bench
  fsci_transfer_bench_meshes fsci::transfer)
