# fsci-coupled-solid: the solid side of a coupled run (SolidCoupling, no
# deal.II header here) with the coupler's Picard loop.
add_executable(fsci-coupled-solid
  main.cpp
  coupled_solid_run.cpp
  coupling_options.cpp
  node_exchange.cpp)
target_link_libraries(fsci-coupled-solid PRIVATE fsci::coupler fsci_solid)
target_compile_options(fsci-coupled-solid PRIVATE -Wall -Wextra)
