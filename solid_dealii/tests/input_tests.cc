// Input handling: gmsh physical names, parameter files with mistakes, and a
// two-body gmsh mesh whose bodies get their own materials.
#include "solid_dealii/elasticity_solver.h"
#include "solid_dealii/field_writer.h"
#include "solid_dealii/gmsh_physical_names.h"
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/input_error.h"
#include "solid_dealii/solid_model.h"
#include "solid_dealii/tests/solid_test_support.h"

#include <cstdlib>
#include <deal.II/base/function.h>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using fsci::solid::InputError;
  using fsci::solid::testing::expect_mentions;
  using fsci::solid::testing::input_error_of;
  using fsci::solid::testing::parameters_from_text;

  std::string
  test_data(const std::string &name)
  {
    const char *directory = std::getenv("FSCI_SOLID_TEST_DATA");
    return std::string(directory ? directory : "data") + "/" + name;
  }

  /** The parameter text of the two-block gmsh mesh up to the Materials
   * subsection's `Bodies`: the subsection is left open, so that the caller
   * can add the bodies' materials before its `end`. */
  std::string
  two_blocks_mesh_and_bodies(const std::string &bodies)
  {
    return "subsection Mesh\n"
           "  set Source = gmsh\n"
           "  set Gmsh file = " +
           test_data("two_blocks.msh") +
           "\n"
           "end\n"
           "subsection Materials\n"
           "  set Bodies = " +
           bodies + "\n";
  }


  TEST(GmshPhysicalNames, AreReadWithDimensionAndTag)
  {
    const auto groups =
      fsci::solid::read_gmsh_physical_names(test_data("two_blocks.msh"));
    ASSERT_EQ(groups.size(), 5u);
    EXPECT_EQ(groups[0].dimension, 1);
    EXPECT_EQ(groups[0].tag, 3);
    EXPECT_EQ(groups[0].name, "left");
    EXPECT_EQ(groups[3].dimension, 2);
    EXPECT_EQ(groups[3].tag, 1);
    EXPECT_EQ(groups[3].name, "left_block");
    EXPECT_EQ(groups[4].name, "right_block");
  }

  TEST(GmshPhysicalNames, TruncatedSectionNamesFileAndLine)
  {
    const std::string file = "truncated_names.msh";
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::ofstream(file)
        << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
        << "$PhysicalNames\n2\n2 1 \"body\"\n$EndPhysicalNames\n";
    MPI_Barrier(MPI_COMM_WORLD);
    const std::string message =
      input_error_of([&] { fsci::solid::read_gmsh_physical_names(file); });
    expect_mentions(message, file);
    expect_mentions(message, "line 7");
  }

  TEST(ParameterFile, UnknownEntryIsNamedWithTheFile)
  {
    const std::string message = input_error_of([] {
      parameters_from_text("unknown_entry.prm",
                           "subsection Materials\n"
                           "  subsection solid\n"
                           "    set Youngs modulus = 1e9\n"
                           "  end\n"
                           "end\n");
    });
    expect_mentions(message, "unknown_entry.prm");
    expect_mentions(message, "Youngs modulus");
  }

  TEST(ParameterFile, ValueOutsideItsPatternIsNamed)
  {
    const std::string message = input_error_of([] {
      parameters_from_text("bad_value.prm",
                           "subsection Materials\n"
                           "  subsection solid\n"
                           "    set Poisson's ratio = 0.7\n"
                           "  end\n"
                           "end\n");
    });
    expect_mentions(message, "bad_value.prm");
    expect_mentions(message, "Poisson's ratio");
    expect_mentions(message, "0.7");
  }

  TEST(ParameterFile, MisspelledBoundaryListsTheMeshBoundaries)
  {
    const auto parameters =
      parameters_from_text("misspelled_boundary.prm",
                           "subsection Boundary conditions\n"
                           "  set Boundaries = x_mn\n"
                           "end\n");
    const std::string message = input_error_of(
      [&] { fsci::solid::SolidModel<2>(*parameters, MPI_COMM_WORLD); });
    expect_mentions(message, "misspelled_boundary.prm");
    expect_mentions(message, "'x_mn'");
    expect_mentions(message, "x_max, x_min, y_max, y_min");
  }

  TEST(ParameterFile, MisspelledBodyListsTheGmshBodies)
  {
    const auto parameters = parameters_from_text(
      "misspelled_body.prm",
      two_blocks_mesh_and_bodies("left_blok, right_block") + "end\n");
    const std::string message = input_error_of(
      [&] { fsci::solid::SolidModel<2>(*parameters, MPI_COMM_WORLD); });
    expect_mentions(message, "'left_blok'");
    expect_mentions(message, "left_block, right_block");
  }

  TEST(ParameterFile, BodyWithoutMaterialIsNamed)
  {
    const auto parameters =
      parameters_from_text("missing_body.prm",
                           two_blocks_mesh_and_bodies("left_block") + "end\n");
    const std::string message = input_error_of(
      [&] { fsci::solid::SolidModel<2>(*parameters, MPI_COMM_WORLD); });
    expect_mentions(message, "'right_block'");
  }

  TEST(ParameterFile, ExpressionWithTooFewComponentsIsNamed)
  {
    const auto parameters =
      parameters_from_text("short_traction.prm",
                           "subsection Boundary conditions\n"
                           "  set Boundaries = x_max\n"
                           "  subsection x_max\n"
                           "    set Mechanical type = traction\n"
                           "    set Traction = 1e6\n"
                           "  end\n"
                           "end\n");
    const std::string message = input_error_of(
      [&] { fsci::solid::SolidModel<2>(*parameters, MPI_COMM_WORLD); });
    expect_mentions(message, "Boundary conditions/x_max/Traction");
    expect_mentions(message, "expected 2");
  }

  TEST(ParameterFile, EmptyFileIsRefused)
  {
    const std::string message = input_error_of([] {
      parameters_from_text("only_comments.prm", "# a comment\n\n   \n");
    });
    expect_mentions(message, "only_comments.prm");
    expect_mentions(message, "is empty");
  }

  TEST(ParameterFile, TimeStepThatDoesNotDivideTheEndTimeIsRefused)
  {
    const auto parameters = parameters_from_text("uneven_steps.prm",
                                                 "subsection Time\n"
                                                 "  set End time = 1\n"
                                                 "  set Time step = 0.3\n"
                                                 "end\n");
    const std::string message = input_error_of(
      [&] { fsci::solid::SolidModel<2>(*parameters, MPI_COMM_WORLD); });
    expect_mentions(message, "uneven_steps.prm");
    expect_mentions(message, "entry 'Time/Time step'");
    // The nearest time steps that do divide it: 3 and 4 steps.
    expect_mentions(message, "0.333333 (3 steps) or 0.25 (4 steps)");
  }

  TEST(ParameterFile, TimeStepsSummingToTheEndTimeUpToRoundOffAreAccepted)
  {
    const auto parameters = parameters_from_text("even_steps.prm",
                                                 "subsection Time\n"
                                                 "  set End time = 0.7\n"
                                                 "  set Time step = 0.1\n"
                                                 "end\n");
    EXPECT_EQ(input_error_of([&] {
                fsci::solid::SolidModel<2>(*parameters, MPI_COMM_WORLD);
              }),
              "");
  }

  /** Meshes with simplices, refused before p4est sees them. */
  template <int dim>
  std::string
  simplex_mesh_error(const std::string &mesh, const std::string &body)
  {
    const auto parameters = parameters_from_text(
      "simplices_" + mesh + ".prm",
      "subsection Mesh\n"
      "  set Dimension = " +
        std::to_string(dim) +
        "\n"
        "  set Source = gmsh\n"
        "  set Gmsh file = " +
        test_data(mesh) +
        "\n"
        "end\n"
        "subsection Materials\n"
        "  set Bodies = " +
        body +
        "\n"
        "end\n");
    return input_error_of(
      [&] { fsci::solid::SolidModel<dim>(*parameters, MPI_COMM_WORLD); });
  }

  TEST(GmshMesh, TrianglesAreAnInputErrorNamingTheFile)
  {
    const std::string message = simplex_mesh_error<2>("triangles.msh", "plate");
    expect_mentions(message, test_data("triangles.msh"));
    expect_mentions(message, "2 triangles among its 2 cells");
  }

  TEST(GmshMesh, TrianglesAmongQuadrilateralsAreAnInputError)
  {
    const std::string message =
      simplex_mesh_error<2>("mixed_cells.msh", "plate");
    expect_mentions(message, "2 triangles among its 3 cells");
    expect_mentions(message, "quadrilaterals only");
  }

  TEST(GmshMesh, TetrahedraAreAnInputError)
  {
    const std::string message =
      simplex_mesh_error<3>("tetrahedra.msh", "block");
    expect_mentions(message, test_data("tetrahedra.msh"));
    expect_mentions(message, "2 tetrahedra among its 2 cells");
    expect_mentions(message, "hexahedra only");
  }

  TEST(Output, DirectoryThatCannotBeCreatedIsAnInputErrorBeforeAnySolve)
  {
    const auto parameters = parameters_from_text(
      "unwritable_output.prm",
      "subsection Output\n"
      "  set Directory = /dev/null/output\n"
      "end\n");
    const fsci::solid::SolidModel<2> model(*parameters, MPI_COMM_WORLD);
    const std::string                message =
      input_error_of([&] { fsci::solid::FieldWriter<2> writer(model); });
    expect_mentions(message, "unwritable_output.prm");
    expect_mentions(message, "entry 'Output/Directory'");
    expect_mentions(message, "/dev/null/output");
  }

  TEST(ParameterFile, DefaultsAreWrittenAndReadBack)
  {
    const std::string file = "written_defaults.prm";
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      fsci::solid::write_default_parameters(file);
    MPI_Barrier(MPI_COMM_WORLD);
    const auto parameters = fsci::solid::read_parameters(file);
    EXPECT_EQ(parameters->mesh.dimension, 2u);
    ASSERT_EQ(parameters->materials.body_names.size(), 1u);
    EXPECT_EQ(parameters->materials.body_names[0], "solid");
    EXPECT_DOUBLE_EQ(parameters->heat.theta, 0.5);
  }

  /**
   * The two blocks in series under a traction t on x = 2, rollers on x = 0
   * and y = 0, ν = 0 so that the blocks do not strain laterally: σ_xx = t in
   * both, u_x = t x / E_left for x ≤ 1 and t / E_left + t (x − 1) / E_right
   * beyond, a piecewise linear field that Q1 represents exactly. Swapped or
   * missing materials would change u.
   */
  class SeriesDisplacement : public Function<2>
  {
  public:
    SeriesDisplacement(const double traction,
                       const double e_left,
                       const double e_right)
        : Function<2>(2)
        , traction(traction)
        , e_left(e_left)
        , e_right(e_right)
    {
    }

    double
    value(const Point<2> &p, const unsigned int component) const override
    {
      if (component == 1)
        return 0.;
      return p[0] <= 1. ? traction * p[0] / e_left :
                          traction / e_left + traction * (p[0] - 1.) / e_right;
    }

  private:
    const double traction, e_left, e_right;
  };

  TEST(GmshMesh, TwoBodiesInSeriesCarryTheirOwnMaterials)
  {
    const double traction = 1e6, e_left = 1e9, e_right = 4e9;
    const auto   parameters =
      parameters_from_text("two_blocks.prm",
                           two_blocks_mesh_and_bodies(
                             "left_block, right_block") +
                             "  subsection left_block\n"
                             "    set Young's modulus = 1e9\n"
                             "    set Poisson's ratio = 0\n"
                             "  end\n"
                             "  subsection right_block\n"
                             "    set Young's modulus = 4e9\n"
                             "    set Poisson's ratio = 0\n"
                             "  end\n"
                             "end\n"
                             "subsection Boundary conditions\n"
                             "  set Boundaries = left, bottom, right\n"
                             "  subsection left\n"
                             "    set Mechanical type = displacement\n"
                             "    set Constrained components = x\n"
                             "  end\n"
                             "  subsection bottom\n"
                             "    set Mechanical type = displacement\n"
                             "    set Constrained components = y\n"
                             "  end\n"
                             "  subsection right\n"
                             "    set Mechanical type = traction\n"
                             "    set Traction = 1e6; 0\n"
                             "  end\n"
                             "end\n"
                             "subsection Linear solver\n"
                             "  set Relative tolerance = 1e-13\n"
                             "end\n");
    fsci::solid::SolidModel<2>       model(*parameters, MPI_COMM_WORLD);
    fsci::solid::HeatSolver<2>       heat(model);
    fsci::solid::ElasticitySolver<2> elasticity(model);
    heat.setup();
    elasticity.setup(heat.dof_handler(), heat.temperature());
    elasticity.solve();
    EXPECT_EQ(model.triangulation.n_global_active_cells(), 32u);

    SymmetricTensor<2, 2> stress;
    stress[0][0] = traction;
    const double stress_error =
      elasticity.max_stress_deviation(stress) / traction;
    const double displacement_error =
      elasticity.max_nodal_displacement_deviation(
        SeriesDisplacement(traction, e_left, e_right)) /
      (traction / e_left);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "  [two blocks] relative stress error " << stress_error
                << ", relative displacement error " << displacement_error
                << std::endl;
    EXPECT_LT(stress_error, 1e-8);
    EXPECT_LT(displacement_error, 1e-8);
  }
} // namespace
