#ifndef FSCI_SOLID_TESTS_SOLID_TEST_SUPPORT_H
#define FSCI_SOLID_TESTS_SOLID_TEST_SUPPORT_H

#include "solid_dealii/parameters.h"

#include <deal.II/base/mpi.h>
#include <fstream>
#include <memory>
#include <string>

namespace fsci::solid::testing
{
  /**
   * Write a parameter file (rank 0) and read it back on every rank, the
   * way fsci-solid reads its input.
   */
  inline std::unique_ptr<SolidParameters>
  parameters_from_text(const std::string &file_name, const std::string &text)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::ofstream(file_name) << text;
    MPI_Barrier(MPI_COMM_WORLD);
    auto parameters = read_parameters(file_name);
    MPI_Barrier(MPI_COMM_WORLD);
    return parameters;
  }
} // namespace fsci::solid::testing

#endif
