// Loads on a plane-strain plate in uniaxial tension or compression,
// σ_xx = s, σ_yy = 0 (so ε_xx = (1 − ν²) s / E, ε_yy = −ν (1 + ν) s / E),
// applied as a traction, a pressure, external nodal forces (the way the
// coupler will pass Tᵀλ) and a prescribed displacement. Q1 represents the
// linear displacement exactly: asserted to 1e-8 relative.
#include "solid_dealii/elasticity_solver.h"
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/solid_model.h"
#include "solid_dealii/tests/solid_test_support.h"

#include <deal.II/base/function.h>
#include <gtest/gtest.h>
#include <sstream>

namespace
{
  using namespace dealii;
  using fsci::solid::testing::parameters_from_text;

  constexpr double youngs_modulus     = 70e9;
  constexpr double poisson_ratio      = 0.25;
  constexpr double applied_stress     = 3e7;
  constexpr double relative_tolerance = 1e-8;

  class LinearDisplacement : public Function<2>
  {
  public:
    explicit LinearDisplacement(const Tensor<1, 2> &strains)
        : Function<2>(2)
        , strains(strains)
    {
    }

    double
    value(const Point<2> &p, const unsigned int component) const override
    {
      return strains[component] * p[component];
    }

  private:
    const Tensor<1, 2> strains;
  };

  /** [0, 2] x [0, 1], 8 x 4 cells, rollers on x = 0 and y = 0. */
  std::string
  plate_parameters(const std::string &x_max_condition)
  {
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Dimension = 2\n"
        << "  set Lower corner = 0, 0\n"
        << "  set Upper corner = 2, 1\n"
        << "  set Subdivisions = 4, 2\n"
        << "  set Global refinements = 1\n"
        << "end\n"
        << "subsection Materials\n"
        << "  subsection solid\n"
        << "    set Young's modulus = " << youngs_modulus << "\n"
        << "    set Poisson's ratio = " << poisson_ratio << "\n"
        << "  end\n"
        << "end\n"
        << "subsection Boundary conditions\n"
        << "  set Boundaries = x_min, y_min, x_max\n"
        << "  subsection x_min\n"
        << "    set Mechanical type = displacement\n"
        << "    set Constrained components = x\n"
        << "  end\n"
        << "  subsection y_min\n"
        << "    set Mechanical type = displacement\n"
        << "    set Constrained components = y\n"
        << "  end\n"
        << "  subsection x_max\n"
        << x_max_condition << "  end\n"
        << "end\n"
        << "subsection Linear solver\n"
        << "  set Relative tolerance = 1e-13\n"
        << "end\n"
        << "subsection Output\n"
        << "  set Interval = 0\n"
        << "end\n";
    return prm.str();
  }

  /** Solve the plate (T = T*: no thermal stress) and check σ_xx = s. */
  void
  check_uniaxial(const std::string &name,
                 const std::string &x_max_condition,
                 const double       expected_stress,
                 const bool         apply_as_nodal_forces = false)
  {
    const auto parameters =
      parameters_from_text(name + ".prm", plate_parameters(x_max_condition));
    fsci::solid::SolidModel<2>       model(*parameters, MPI_COMM_WORLD);
    fsci::solid::HeatSolver<2>       heat(model);
    fsci::solid::ElasticitySolver<2> elasticity(model);
    heat.setup();
    elasticity.setup(heat.dof_handler(), heat.temperature());

    if (apply_as_nodal_forces)
      {
        // The consistent nodal forces of a uniform traction s on x = 2 for
        // Q1 with face cells of height h: s h at interior nodes, s h / 2 at
        // the two ends; written here without the solver's face assembly.
        const double                                 h = 0.25;
        fsci::solid::ElasticitySolver<2>::VectorType forces(
          elasticity.locally_owned_dofs(), MPI_COMM_WORLD);
        const auto &fe = elasticity.dof_handler().get_fe();
        std::vector<types::global_dof_index> dof_indices(fe.n_dofs_per_cell());
        for (const auto &cell :
             elasticity.dof_handler().active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(dof_indices);
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                {
                  const auto [component, vertex] =
                    fe.system_to_component_index(i);
                  const Point<2> &x = cell->vertex(vertex);
                  if (component == 0 && std::abs(x[0] - 2.) < 1e-12 &&
                      elasticity.locally_owned_dofs().is_element(
                        dof_indices[i]))
                    {
                      const bool at_end =
                        std::abs(x[1]) < 1e-12 || std::abs(x[1] - 1.) < 1e-12;
                      forces(dof_indices[i]) =
                        expected_stress * h * (at_end ? 0.5 : 1.);
                    }
                }
            }
        forces.compress(VectorOperation::insert);
        elasticity.set_external_nodal_forces(forces);
      }
    elasticity.solve();

    SymmetricTensor<2, 2> stress;
    stress[0][0] = expected_stress;
    Tensor<1, 2> strains;
    strains[0] =
      (1. - poisson_ratio * poisson_ratio) * expected_stress / youngs_modulus;
    strains[1] =
      -poisson_ratio * (1. + poisson_ratio) * expected_stress / youngs_modulus;
    const double stress_error =
      elasticity.max_stress_deviation(stress) / std::abs(expected_stress);
    const double displacement_error =
      elasticity.max_nodal_displacement_deviation(LinearDisplacement(strains)) /
      (2. * std::abs(strains[0]));
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "  [" << name << "] relative stress error " << stress_error
                << ", relative displacement error " << displacement_error
                << std::endl;
    EXPECT_LT(stress_error, relative_tolerance);
    EXPECT_LT(displacement_error, relative_tolerance);
  }

  TEST(ElasticityLoads, TractionGivesUniaxialStress)
  {
    check_uniaxial("traction_plate",
                   "    set Mechanical type = traction\n"
                   "    set Traction = 3e7; 0\n",
                   applied_stress);
  }

  TEST(ElasticityLoads, PressurePushesAlongTheInwardNormal)
  {
    check_uniaxial("pressure_plate",
                   "    set Mechanical type = pressure\n"
                   "    set Pressure = 3e7\n",
                   -applied_stress);
  }

  TEST(ElasticityLoads, ExternalNodalForcesActLikeTheirTraction)
  {
    check_uniaxial("nodal_force_plate",
                   "    set Mechanical type = free\n",
                   applied_stress,
                   /*apply_as_nodal_forces=*/true);
  }
} // namespace

namespace
{
  TEST(ElasticityLoads, PrescribedDisplacementStretchesThePlate)
  {
    // u_x = 1e-3 on x = 2 (y free there): ε_xx = 5e-4 and, with σ_yy = 0,
    // σ_xx = E ε_xx / (1 − ν²).
    const double strain = 1e-3 / 2.;
    check_uniaxial("stretched_plate",
                   "    set Mechanical type = displacement\n"
                   "    set Constrained components = x\n"
                   "    set Displacement = 1e-3; 0\n",
                   youngs_modulus * strain /
                     (1. - poisson_ratio * poisson_ratio));
  }
} // namespace

namespace
{
  /** u_y = b (y² − 4) / (2 E), u_x = 0: the hanging column with ν = 0. */
  class HangingColumnDisplacement : public Function<2>
  {
  public:
    HangingColumnDisplacement(const double weight_density, const double modulus)
        : Function<2>(2)
        , weight_density(weight_density)
        , modulus(modulus)
    {
    }

    double
    value(const Point<2> &p, const unsigned int component) const override
    {
      return component == 0 ?
               0. :
               weight_density * (p[1] * p[1] - 4.) / (2. * modulus);
    }

  private:
    const double weight_density, modulus;
  };

  TEST(ElasticityLoads, BodyForceHangsAColumnFromItsTop)
  {
    // [0, 1] x [0, 2] held at y = 2 (u_y = 0) and on x = 0 (u_x = 0), free
    // below, under its weight b = 8e4 N/m³ downward, ν = 0: σ_yy = b y and
    // the quadratic u_y above, which Q2 represents exactly.
    const double weight_density = 8e4;
    const auto   parameters =
      parameters_from_text("hanging_column.prm",
                           "subsection Mesh\n"
                           "  set Upper corner = 1, 2\n"
                           "  set Subdivisions = 2, 4\n"
                           "  set Polynomial degree = 2\n"
                           "end\n"
                           "subsection Materials\n"
                           "  subsection solid\n"
                           "    set Young's modulus = 70e9\n"
                           "    set Poisson's ratio = 0\n"
                           "    set Body force = 0; -8e4\n"
                           "  end\n"
                           "end\n"
                           "subsection Boundary conditions\n"
                           "  set Boundaries = x_min, y_max\n"
                           "  subsection x_min\n"
                           "    set Mechanical type = displacement\n"
                           "    set Constrained components = x\n"
                           "  end\n"
                           "  subsection y_max\n"
                           "    set Mechanical type = displacement\n"
                           "    set Constrained components = y\n"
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
    const double tip_displacement = weight_density * 4. / (2. * 70e9);
    const double displacement_error =
      elasticity.max_nodal_displacement_deviation(
        HangingColumnDisplacement(weight_density, 70e9)) /
      tip_displacement;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "  [hanging column Q2] relative displacement error "
                << displacement_error << std::endl;
    EXPECT_LT(displacement_error, relative_tolerance);
  }
} // namespace
