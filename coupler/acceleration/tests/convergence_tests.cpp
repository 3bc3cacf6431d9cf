#include "coupler/acceleration/acceleration.hpp"
#include "coupler/acceleration/convergence.hpp"
#include "coupler/acceleration/tests/linear_maps.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>

using namespace fsci::coupler;
using fsci::coupler::test_support::LinearMap;
using fsci::coupler::test_support::symmetric_map;

TEST(ConvergenceMonitor, WeightsEnterTheResidualNorm)
{
  ConvergenceOptions options;
  options.relative_tolerance = 1e-12;
  ConvergenceMonitor monitor(options, {2.0, 1.0});
  // w∘(H − x) = (2·3, 1·4), w∘H = (2·1, 1·1).
  const auto check = monitor.check({-2.0, -3.0}, {1.0, 1.0});
  EXPECT_DOUBLE_EQ(check.residual, std::sqrt(52.0));
  EXPECT_DOUBLE_EQ(check.relative_residual, std::sqrt(52.0) / std::sqrt(5.0));
  EXPECT_EQ(check.verdict, Verdict::iterate);
  EXPECT_EQ(check.iteration, 1);

  ConvergenceMonitor unweighted(options, {1.0, 1.0});
  EXPECT_DOUBLE_EQ(unweighted.check({-2.0, -3.0}, {1.0, 1.0}).residual, 5.0);
}

TEST(ConvergenceMonitor, RelativeAndAbsoluteTolerances)
{
  ConvergenceOptions options;
  options.relative_tolerance = 1e-3;
  ConvergenceMonitor relative(options, {1.0, 1.0});
  // ||r|| = 5e-4, ||H|| = 1: converged; ||r|| = 2e-3: not.
  EXPECT_EQ(relative.check({1.0, -5e-4}, {1.0, 0.0}).verdict,
            Verdict::converged);
  EXPECT_EQ(relative.check({1.0, -2e-3}, {1.0, 0.0}).verdict, Verdict::iterate);

  options.relative_tolerance = 0;
  options.absolute_tolerance = 1e-2;
  ConvergenceMonitor absolute(options, {1.0, 1.0});
  EXPECT_EQ(absolute.check({100.0, 0.0}, {100.005, 0.0}).verdict,
            Verdict::converged);
  EXPECT_EQ(absolute.check({100.0, 0.0}, {100.02, 0.0}).verdict,
            Verdict::iterate);
}

TEST(ConvergenceMonitor, NonFiniteOutputIsDivergenceNamingTheEntry)
{
  ConvergenceMonitor monitor(ConvergenceOptions{}, {1.0, 1.0, 1.0});
  const auto         nan_check =
    monitor.check({0.0, 0.0, 0.0}, {1.0, std::nan(""), 2.0});
  EXPECT_EQ(nan_check.verdict, Verdict::diverged);
  EXPECT_EQ(nan_check.reason, "non-finite value in entry 1");
  EXPECT_TRUE(nan_check.stop_run);
  const auto inf_check =
    monitor.check({0.0, 0.0, 0.0},
                  {1.0, 2.0, -std::numeric_limits<double>::infinity()});
  EXPECT_EQ(inf_check.verdict, Verdict::diverged);
  EXPECT_EQ(inf_check.reason, "non-finite value in entry 2");
}

TEST(ConvergenceMonitor, DivergentMapIsReportedWhenTheResidualGrowsByTheFactor)
{
  // H(x) = 2x + 1 under ω = 1: r_k = 2^(k−1) r_1, so the residual first
  // exceeds 1e6 times the first at 2^20: iteration 21.
  const LinearMap     map = symmetric_map({2.0}, {-1.0});
  AccelerationOptions relaxation;
  relaxation.scheme                = "constant";
  relaxation.initial_relaxation    = 1.0;
  auto                acceleration = Acceleration::create(relaxation, {1.0});
  ConvergenceMonitor  monitor(ConvergenceOptions{}, {1.0});
  std::vector<double> x = {0.0};
  ConvergenceCheck    check;
  do
    {
      const auto output = map(x);
      check             = monitor.check(x, output);
      x                 = acceleration->next(x, output);
    }
  while (check.verdict == Verdict::iterate);
  EXPECT_EQ(check.verdict, Verdict::diverged);
  EXPECT_EQ(check.iteration, 21);
  EXPECT_TRUE(check.stop_run);
  EXPECT_NE(check.reason.find("exceeds 1e+06 times"), std::string::npos)
    << check.reason;
  EXPECT_EQ(check.reason.find('\n'), std::string::npos);
}

TEST(ConvergenceMonitor, MaximumIterationsStopsOrAcceptsAsConfigured)
{
  for (const bool stop : {true, false})
    {
      ConvergenceOptions options;
      options.maximum_iterations         = 4;
      options.stop_at_maximum_iterations = stop;
      ConvergenceMonitor monitor(options, {1.0});
      ConvergenceCheck   check;
      for (int k = 0; k < 4; ++k)
        check = monitor.check({0.0}, {1.0});
      EXPECT_EQ(check.verdict, Verdict::maximum_iterations);
      EXPECT_EQ(check.iteration, 4);
      EXPECT_EQ(check.stop_run, stop);
      EXPECT_NE(check.reason.find("not converged in 4 iterations"),
                std::string::npos)
        << check.reason;

      monitor.start_time_step();
      check = monitor.check({0.0}, {1.0});
      EXPECT_EQ(check.iteration, 1);
      EXPECT_EQ(check.verdict, Verdict::iterate);
    }
}

TEST(ConvergenceMonitor, BadOptionsAreRejectedNamingTheKey)
{
  const auto message_of = [](const ConvergenceOptions &options) {
    try
      {
        validate(options);
      }
    catch (const std::invalid_argument &error)
      {
        return std::string(error.what());
      }
    return std::string("accepted");
  };
  ConvergenceOptions options;
  EXPECT_EQ(message_of(options), "accepted");
  options.maximum_iterations = 0;
  EXPECT_NE(message_of(options).find("maximum_iterations"), std::string::npos);
  options                   = ConvergenceOptions{};
  options.divergence_factor = 1;
  EXPECT_NE(message_of(options).find("divergence_factor"), std::string::npos);
  options                    = ConvergenceOptions{};
  options.relative_tolerance = -1;
  EXPECT_NE(message_of(options).find("relative_tolerance"), std::string::npos);
  options.relative_tolerance = 0;
  EXPECT_NE(message_of(options).find("absolute_tolerance"), std::string::npos);
  EXPECT_THROW(ConvergenceMonitor(ConvergenceOptions{}, {1.0, -1.0}),
               std::invalid_argument);
}
