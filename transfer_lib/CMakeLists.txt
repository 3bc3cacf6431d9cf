# transfer_lib: L2 projections between non-matching meshes. No OpenFOAM or
# deal.II here; CGAL stays behind the .cpp files of broadphase/ (and the test
# oracle), never in a public header.
find_package(CGAL REQUIRED)
find_package(OpenMP REQUIRED)

add_library(fsci_transfer)
add_library(fsci::transfer ALIAS fsci_transfer)
# Headers are included as "transfer_lib/<module>/<header>.hpp".
target_include_directories(fsci_transfer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsci_transfer PRIVATE CGAL::CGAL PUBLIC OpenMP::OpenMP_CXX)
target_compile_options(fsci_transfer PRIVATE -Wall -Wextra)
set_target_properties(fsci_transfer PROPERTIES POSITION_INDEPENDENT_CODE ON)

# fsci_transfer_test(<name> <sources...>): one gtest executable of a module,
# built beside the module's sources and registered with ctest.
function(fsci_transfer_test name)
  if(NOT FSCI_BUILD_TESTS)
    return()
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fsci::transfer GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

foreach(module mesh geometry broadphase projection mortar io cli bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
