// cantilever: free vibration of a slender clamped beam (L/H = 20, ν = 0 so
// that plane strain is the Euler–Bernoulli beam of modulus E) released at
// t = 0 from its static deflection under a tip load. The period measured
// from the zero crossings of the tip deflection is compared with the first
// Euler–Bernoulli eigenfrequency f1 = (1.8751²/2π) √(E I / (ρ A L⁴)), and
// the energy of the free vibration is followed over 100 periods.
#include "solid_dealii/elasticity_solver.h"
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/solid_model.h"
#include "solid_dealii/tests/solid_test_support.h"

#include <cmath>
#include <deal.II/base/numbers.h>
#include <gtest/gtest.h>
#include <sstream>
#include <vector>

namespace
{
  using namespace dealii;
  using fsci::solid::testing::parameters_from_text;

  constexpr double length         = 1.;
  constexpr double height         = 0.05;
  constexpr double youngs_modulus = 200e9;
  constexpr double density        = 7800.;

  double
  euler_bernoulli_first_frequency()
  {
    const double beta_l = 1.8751040687119611;
    // I / A = H² / 12 for a rectangular section.
    return beta_l * beta_l / (2. * numbers::PI) *
           std::sqrt(youngs_modulus * height * height /
                     (12. * density * std::pow(length, 4)));
  }

  struct FreeVibration
  {
    /** From the zero crossings of the tip deflection. */
    double period;
    /** max |w| over the last period against the first, minus 1. */
    double amplitude_drift;
    /**
     * max over the steps n ≥ 1 of |E_n / E_1 − 1|, E = kinetic + elastic
     * energy. Step 1 is the reference because the release of the load
     * between t = 0 and t = Δt does work in the trapezoidal rule.
     */
    double energy_drift;
  };

  /** n_periods periods of steps_per_period Newmark steps (β = 1/4, γ = 1/2). */
  FreeVibration
  simulate_free_vibration(const unsigned int degree,
                          const unsigned int cells_along,
                          const unsigned int cells_across,
                          const unsigned int steps_per_period,
                          const unsigned int n_periods)
  {
    const double       expected_period = 1. / euler_bernoulli_first_frequency();
    const double       time_step       = expected_period / steps_per_period;
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Upper corner = " << length << ", " << height << "\n"
        << "  set Subdivisions = " << cells_along << ", " << cells_across
        << "\n"
        << "  set Polynomial degree = " << degree << "\n"
        << "end\n"
        << "subsection Materials\n"
        << "  subsection solid\n"
        << "    set Young's modulus = " << youngs_modulus << "\n"
        << "    set Poisson's ratio = 0\n"
        << "    set Density = " << density << "\n"
        << "  end\n"
        << "end\n"
        << "subsection Boundary conditions\n"
        << "  set Boundaries = x_min, x_max\n"
        << "  subsection x_min\n"
        << "    set Mechanical type = displacement\n"
        << "  end\n"
        << "  subsection x_max\n"
        << "    set Mechanical type = traction\n"
        << "    set Traction = 0; if(t <= 0, -1e5, 0)\n"
        << "  end\n"
        << "end\n"
        << "subsection Time\n"
        << "  set Scheme = newmark\n"
        << "  set Time step = " << time_step << "\n"
        << "end\n"
        << "subsection Linear solver\n"
        << "  set Relative tolerance = 1e-12\n"
        << "end\n";
    const auto parameters = parameters_from_text("cantilever.prm", prm.str());
    fsci::solid::SolidModel<2>       model(*parameters, MPI_COMM_WORLD);
    fsci::solid::HeatSolver<2>       heat(model);
    fsci::solid::ElasticitySolver<2> elasticity(model);
    heat.setup();
    elasticity.setup(heat.dof_handler(), heat.temperature());
    const types::boundary_id tip = 1; // x_max of the built-in rectangle

    model.set_time(0.);
    elasticity.solve();
    std::vector<double> deflections{
      elasticity.boundary_mean_displacement(tip, 1)};
    double first_step_energy = 0., energy_drift = 0.;
    for (unsigned int step = 1; step <= n_periods * steps_per_period; ++step)
      {
        model.set_time(step * time_step);
        elasticity.advance_newmark(time_step);
        deflections.push_back(elasticity.boundary_mean_displacement(tip, 1));
        const double energy =
          elasticity.kinetic_energy() + elasticity.elastic_energy();
        if (step == 1)
          first_step_energy = energy;
        energy_drift =
          std::max(energy_drift, std::abs(energy / first_step_energy - 1.));
      }

    std::vector<double> crossings;
    for (unsigned int i = 1; i < deflections.size(); ++i)
      if ((deflections[i - 1] < 0.) != (deflections[i] < 0.))
        crossings.push_back(
          time_step *
          (i - 1 + deflections[i - 1] / (deflections[i - 1] - deflections[i])));
    // Two crossings per period; fewer than two leaves no period at all.
    EXPECT_GE(crossings.size(), 2u);
    const double period =
      crossings.size() < 2 ?
        0. :
        2. * (crossings.back() - crossings.front()) / (crossings.size() - 1);

    double first_amplitude = 0., last_amplitude = 0.;
    for (unsigned int i = 0; i <= steps_per_period; ++i)
      {
        first_amplitude = std::max(first_amplitude, std::abs(deflections[i]));
        last_amplitude =
          std::max(last_amplitude,
                   std::abs(deflections[deflections.size() - 1 - i]));
      }
    return {period, last_amplitude / first_amplitude - 1., energy_drift};
  }

  TEST(CantileverDynamics, FirstPeriodMatchesEulerBernoulli)
  {
    const double expected_period = 1. / euler_bernoulli_first_frequency();
    const FreeVibration result   = simulate_free_vibration(2, 40, 2, 100, 5);
    const double        relative_error = result.period / expected_period - 1.;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "  [cantilever Q2 40x2, 100 steps/period, 5 periods] "
                << "period " << result.period << " s, Euler-Bernoulli "
                << expected_period << " s, relative difference "
                << relative_error << ", amplitude drift "
                << result.amplitude_drift << std::endl;
    // Shear and rotary inertia (Timoshenko) lengthen the period of a beam
    // with L/H = 20 by a few 1e-3; the trapezoidal rule adds (ω Δt)²/12
    // = 3e-4 at 100 steps per period.
    EXPECT_GT(relative_error, 0.);
    EXPECT_LT(relative_error, 5e-3);
    // β = 1/4, γ = 1/2 does not damp: the amplitude is kept (up to the
    // beating of the higher modes the release excites).
    EXPECT_LT(std::abs(result.amplitude_drift), 2e-2);
  }

  TEST(CantileverDynamics, TrapezoidalNewmarkConservesEnergyOver100Periods)
  {
    // The discrete energy vᵀMv/2 + uᵀKu/2 of the trapezoidal rule is
    // constant without loads, whatever the step: 20 steps per period keep
    // the run short. The drift left is the solver tolerance's.
    const FreeVibration result = simulate_free_vibration(2, 20, 2, 20, 100);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "  [cantilever Q2 20x2, 20 steps/period, 100 periods] "
                << "relative energy drift " << result.energy_drift << std::endl;
    EXPECT_LT(result.energy_drift, 1e-8);
  }
} // namespace
