// Field output: a short heated run writes one HDF5 file per written step and
// an XDMF series that names the fields, on any number of ranks.
#include "solid_dealii/input_error.h"
#include "solid_dealii/tests/solid_test_support.h"
#include "solid_dealii/thermo_elastic_problem.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace
{
  using fsci::solid::testing::parameters_from_text;

  unsigned int
  count_of(const std::string &text, const std::string &pattern)
  {
    unsigned int count = 0;
    for (auto position = text.find(pattern); position != std::string::npos;
         position      = text.find(pattern, position + 1))
      ++count;
    return count;
  }

  TEST(FieldOutput, XdmfSeriesListsTheWrittenStepsAndFields)
  {
    const std::string directory = "field_output_run";
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::remove_all(directory);
    const auto parameters = parameters_from_text(
      "field_output.prm",
      "subsection Mesh\n"
      "  set Dimension = 3\n"
      "  set Upper corner = 1, 0.2, 0.2\n"
      "  set Subdivisions = 10, 2, 2\n"
      "end\n"
      "subsection Boundary conditions\n"
      "  set Boundaries = x_min\n"
      "  subsection x_min\n"
      "    set Mechanical type = displacement\n"
      "    set Thermal type = temperature\n"
      "    set Temperature = 400\n"
      "  end\n"
      "end\n"
      "subsection Time\n"
      "  set End time = 4\n"
      "  set Time step = 1\n"
      "end\n"
      "subsection Heat\n"
      "  set Enabled = true\n"
      "end\n"
      "subsection Output\n"
      "  set Directory = " +
        directory +
        "\n"
        "  set Base name = bar\n"
        "  set Interval = 2\n"
        "  set Probes = tip: 1, 0.2, 0.2; root: 0, 0.1, 0.1\n"
        "end\n");
    fsci::solid::ThermoElasticProblem<3> problem(*parameters, MPI_COMM_WORLD);
    problem.run();
    MPI_Barrier(MPI_COMM_WORLD);

    // Steps 0, 2 and 4 are written.
    for (const std::string step : {"00000", "00002", "00004"})
      EXPECT_TRUE(std::filesystem::exists(directory + "/bar_" + step + ".h5"))
        << step;
    EXPECT_FALSE(std::filesystem::exists(directory + "/bar_00001.h5"));

    std::ifstream      xdmf(directory + "/bar.xdmf");
    std::ostringstream text;
    text << xdmf.rdbuf();
    const std::string series = text.str();
    EXPECT_EQ(count_of(series, "<Time Value="), 3u);
    EXPECT_EQ(count_of(series, "<Time Value=\"4\"/>"), 1u);
    for (const std::string field : {"displacement",
                                    "velocity",
                                    "temperature",
                                    "von_mises",
                                    "stress_xx",
                                    "stress_yz"})
      EXPECT_EQ(count_of(series, "Attribute Name=\"" + field + "\""), 3u)
        << field;

    // Probes: every step (0 to 4), both points. The root sits on the
    // clamped, heated face: u = 0 there and T = 400 K once heating began.
    std::ifstream csv(directory + "/bar_probes.csv");
    std::string   line;
    std::getline(csv, line);
    EXPECT_EQ(line,
              "time,probe,displacement_x,displacement_y,displacement_z,"
              "velocity_x,velocity_y,velocity_z,temperature");
    unsigned int rows = 0;
    while (std::getline(csv, line))
      ++rows;
    EXPECT_EQ(rows, 10u);
    const auto &last = problem.point_probes().last_values();
    ASSERT_EQ(last.size(), 2u);
    EXPECT_NEAR(last[1][0], 0., 1e-15);
    EXPECT_NEAR(last[1][6], 400., 1e-9);
    // The heated bar lengthens: the free end moves in +x.
    EXPECT_GT(last[0][0], 0.);
  }

  TEST(FieldOutput, ProbeOutsideTheMeshIsNamedBeforeAnySolve)
  {
    const auto parameters = parameters_from_text("probe_outside.prm",
                                                 "subsection Output\n"
                                                 "  set Interval = 0\n"
                                                 "  set Probes = far: 3, 3\n"
                                                 "end\n");
    // The model alone, without solvers: the probes are checked when they
    // are read.
    const fsci::solid::SolidModel<2> model(*parameters, MPI_COMM_WORLD);
    try
      {
        fsci::solid::PointProbes<2> probes(model);
        ADD_FAILURE() << "no error for a probe outside the mesh";
      }
    catch (const fsci::solid::InputError &error)
      {
        EXPECT_NE(std::string(error.what()).find("'far'"), std::string::npos)
          << error.what();
      }
  }
} // namespace
