#ifndef FSCI_SOLID_TESTS_SOLID_TEST_SUPPORT_H
#define FSCI_SOLID_TESTS_SOLID_TEST_SUPPORT_H

#include "solid_dealii/input_error.h"
#include "solid_dealii/parameters.h"

#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <memory>
#include <stdexcept>
#include <string>

namespace fsci::solid::testing
{
  /** Whether this is rank 0 of MPI_COMM_WORLD, the rank that writes files. */
  inline bool
  is_root()
  {
    return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  /** The message of the InputError that `action` throws ("" if none). */
  inline std::string
  input_error_of(const std::function<void()> &action)
  {
    try
      {
        action();
      }
    catch (const InputError &error)
      {
        return error.what();
      }
    return "";
  }

  inline void
  expect_mentions(const std::string &message, const std::string &text)
  {
    EXPECT_NE(message.find(text), std::string::npos)
      << "'" << text << "' is not in the message: " << message;
  }

  /**
   * Write a parameter file (rank 0) and read it back on every rank, the
   * way fsci-solid reads its input.
   */
  inline std::unique_ptr<SolidParameters>
  parameters_from_text(const std::string &file_name, const std::string &text)
  {
    if (is_root())
      std::ofstream(file_name) << text;
    MPI_Barrier(MPI_COMM_WORLD);
    auto parameters = read_parameters(file_name);
    MPI_Barrier(MPI_COMM_WORLD);
    return parameters;
  }

  /**
   * The parameter text of Cook's membrane through the application: the gmsh
   * mesh tests/data/cook_membrane_4.msh (N = 4), the nearly incompressible
   * neo-Hookean law with Q2 (so the P1 dilatation), 10 quasi-static load
   * steps and the tip probe at (0.048, 0.060). `extra_sections` (e.g. a
   * `Linear solver` subsection) go before the Output subsection, whose
   * directory is `output_directory`. The reference tip displacement is
   * 6.88212 mm (cook_membrane_tests.cc). Throws if FSCI_SOLID_TEST_DATA is
   * not set, since the mesh lives there.
   */
  inline std::string
  cook_membrane_parameter_text(const std::string &output_directory,
                               const std::string &extra_sections = "")
  {
    const char *data_directory = std::getenv("FSCI_SOLID_TEST_DATA");
    if (data_directory == nullptr)
      throw std::runtime_error("FSCI_SOLID_TEST_DATA is not set");
    return "subsection Mesh\n"
           "  set Dimension = 2\n"
           "  set Source = gmsh\n"
           "  set Gmsh file = " +
           std::string(data_directory) +
           "/cook_membrane_4.msh\n"
           "  set Polynomial degree = 2\n"
           "end\n"
           "subsection Materials\n"
           "  set Bodies = membrane\n"
           "  subsection membrane\n"
           "    set Material law = nearly incompressible neo-Hookean\n"
           // μ = 80.194 MPa, ν = 0.4999: E = 2 μ (1 + ν).
           "    set Young's modulus = 240565961.2\n"
           "    set Poisson's ratio = 0.4999\n"
           "  end\n"
           "end\n"
           "subsection Boundary conditions\n"
           "  set Boundaries = clamped, loaded\n"
           "  subsection clamped\n"
           "    set Mechanical type = displacement\n"
           "    set Constrained components = x, y\n"
           "    set Displacement = 0; 0\n"
           "  end\n"
           "  subsection loaded\n"
           "    set Mechanical type = traction\n"
           "    set Traction = 0; 6.25e6 * t\n"
           "  end\n"
           "end\n"
           "subsection Time\n"
           "  set Scheme = quasi-static\n"
           "  set End time = 1\n"
           "  set Time step = 0.1\n"
           "end\n" +
           extra_sections +
           "subsection Output\n"
           "  set Directory = " +
           output_directory +
           "\n"
           "  set Interval = 0\n"
           "  set Probes = tip: 0.048, 0.060\n"
           "end\n";
  }
} // namespace fsci::solid::testing

#endif
