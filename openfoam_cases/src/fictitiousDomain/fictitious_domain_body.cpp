#include "fictitious_domain_body.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace fsci::fluid
{
  namespace
  {
    Vector
    cross(const Vector &a, const Vector &b)
    {
      return {a[1] * b[2] - a[2] * b[1],
              a[2] * b[0] - a[0] * b[2],
              a[0] * b[1] - a[1] * b[0]};
    }

    double
    norm(const Vector &a)
    {
      return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    }

    // Rotation of `x` by the angle |axis_times_angle| about that axis
    // (Rodrigues' formula).
    Vector
    rotate(const Vector &x, const Vector &axis_times_angle)
    {
      const double angle = norm(axis_times_angle);
      if (angle == 0.0)
        return x;
      const Vector axis{axis_times_angle[0] / angle,
                        axis_times_angle[1] / angle,
                        axis_times_angle[2] / angle};
      const Vector axis_cross_x = cross(axis, x);
      const double axis_dot_x =
        axis[0] * x[0] + axis[1] * x[1] + axis[2] * x[2];
      const double c = std::cos(angle), s = std::sin(angle);
      Vector       result;
      for (int d = 0; d < 3; ++d)
        result[d] =
          x[d] * c + axis_cross_x[d] * s + axis[d] * axis_dot_x * (1.0 - c);
      return result;
    }

    // Round-off of the clipping may put chi a few ulps outside [0, 1]; more
    // than this means overlapping body cells (chi > 1) or a broken mesh.
    constexpr double covered_fraction_tolerance = 1e-9;
  } // namespace

  bool
  RigidMotion::is_fixed() const
  {
    return norm(velocity) == 0.0 && norm(angular_velocity) == 0.0;
  }

  Vector
  RigidMotion::position(const Vector &reference, const double time) const
  {
    const Vector relative{reference[0] - rotation_centre[0],
                          reference[1] - rotation_centre[1],
                          reference[2] - rotation_centre[2]};
    const Vector rotated = rotate(relative,
                                  {angular_velocity[0] * time,
                                   angular_velocity[1] * time,
                                   angular_velocity[2] * time});
    Vector       result;
    for (int d = 0; d < 3; ++d)
      result[d] = rotation_centre[d] + velocity[d] * time + rotated[d];
    return result;
  }

  Vector
  RigidMotion::velocity_at(const Vector &current, const double time) const
  {
    Vector arm;
    for (int d = 0; d < 3; ++d)
      arm[d] = current[d] - (rotation_centre[d] + velocity[d] * time);
    const Vector rotational = cross(angular_velocity, arm);
    return {velocity[0] + rotational[0],
            velocity[1] + rotational[1],
            velocity[2] + rotational[2]};
  }

  FictitiousDomainBody::FictitiousDomainBody(
    transfer::FiniteElementMesh     body,
    RigidMotion                     motion_,
    const transfer::PolyhedralMesh &fluid,
    std::vector<double>             cell_volumes,
    std::vector<double>             cell_centres,
    const double                    time,
    const int                       threads)
      : reference_body(std::move(body))
      , motion(motion_)
      , volumes(std::move(cell_volumes))
      , centres(std::move(cell_centres))
      , current_time(time)
  {
    const std::string &body_name = reference_body.name;
    if (reference_body.dim != fluid.dim)
      throw transfer::InputError(
        body_name + ": the body mesh is " + std::to_string(reference_body.dim) +
        "D but the fluid mesh is " + std::to_string(fluid.dim) + "D");
    if (fluid.dim == 2 &&
        (motion.velocity[2] != 0.0 || motion.angular_velocity[0] != 0.0 ||
         motion.angular_velocity[1] != 0.0))
      throw transfer::InputError(
        body_name +
        ": a 2D body moves in the xy plane only (velocity z and angular "
        "velocity x, y must be 0)");
    if (static_cast<transfer::Index>(volumes.size()) != fluid.n_cells())
      throw transfer::InputError(
        fluid.name + ": " + std::to_string(volumes.size()) +
        " cell volumes for " + std::to_string(fluid.n_cells()) + " cells");
    if (centres.size() != 3 * volumes.size())
      throw transfer::InputError(
        fluid.name + ": " + std::to_string(centres.size()) +
        " cell centre coordinates for " + std::to_string(fluid.n_cells()) +
        " cells (3 each)");

    const std::vector<double> measures =
      transfer::cell_measures(fluid, threads);
    characteristic_length.resize(measures.size());
    for (std::size_t c = 0; c < measures.size(); ++c)
      characteristic_length[c] = std::pow(measures[c], 1.0 / fluid.dim);

    transfer::ProjectionOptions options;
    options.threads                        = threads;
    transfer::FiniteElementMesh moved_body = reference_body;
    moved_body.points                      = moved_points(time);
    projection.emplace(
      transfer::L2Projection::nodal_to_cellwise(moved_body, fluid, options));
    lambda.assign(3 * volumes.size(), 0.0);
    recompute_cell_data();
  }

  std::vector<double>
  FictitiousDomainBody::moved_points(const double time) const
  {
    const int           dim = reference_body.dim;
    std::vector<double> points(reference_body.points.size());
    for (transfer::Index node = 0; node < reference_body.n_nodes(); ++node)
      {
        Vector reference{};
        for (int d = 0; d < dim; ++d)
          reference[d] = reference_body.points[dim * node + d];
        const Vector moved = motion.position(reference, time);
        for (int d = 0; d < dim; ++d)
          points[dim * node + d] = moved[d];
      }
    return points;
  }

  std::vector<double>
  FictitiousDomainBody::nodal_velocities(const std::vector<double> &points,
                                         const double               time) const
  {
    const int           dim = reference_body.dim;
    std::vector<double> velocities(points.size());
    for (transfer::Index node = 0; node < reference_body.n_nodes(); ++node)
      {
        Vector current{};
        for (int d = 0; d < dim; ++d)
          current[d] = points[dim * node + d];
        const Vector velocity = motion.velocity_at(current, time);
        for (int d = 0; d < dim; ++d)
          velocities[dim * node + d] = velocity[d];
      }
    return velocities;
  }

  void
  FictitiousDomainBody::recompute_cell_data()
  {
    chi = projection->covered_fraction();
    for (std::size_t c = 0; c < chi.size(); ++c)
      {
        if (chi[c] < -covered_fraction_tolerance ||
            chi[c] > 1.0 + covered_fraction_tolerance)
          {
            std::ostringstream message;
            message << reference_body.name << ": covered fraction " << chi[c]
                    << " of fluid cell " << c
                    << " is outside [0, 1] (overlapping or inverted body "
                       "cells)";
            throw transfer::InputError(message.str());
          }
        chi[c] = std::clamp(chi[c], 0.0, 1.0);
        // A cell the moving body has left must not bring back a stale
        // multiplier when the body covers it again.
        if (chi[c] == 0.0)
          for (int d = 0; d < 3; ++d)
            lambda[3 * c + d] = 0.0;
      }

    const int dim = reference_body.dim;
    solid_cell_velocity.assign(3 * chi.size(), 0.0);
    if (motion.is_fixed())
      return;
    const std::vector<double> velocity_per_cell = projection->apply(
      nodal_velocities(moved_points(current_time), current_time), dim);
    for (std::size_t c = 0; c < chi.size(); ++c)
      for (int d = 0; d < dim; ++d)
        solid_cell_velocity[3 * c + d] = velocity_per_cell[dim * c + d];
  }

  void
  FictitiousDomainBody::move_to(const double time)
  {
    if (motion.is_fixed() || time == current_time)
      return;
    current_time = time;
    projection->update_points(moved_points(time));
    recompute_cell_data();
  }

  std::vector<double>
  FictitiousDomainBody::penalty(const double penalty_factor,
                                const double time_step,
                                const double viscosity) const
  {
    if (!(penalty_factor > 0.0) || !(time_step > 0.0) || !(viscosity >= 0.0))
      {
        std::ostringstream message;
        message << reference_body.name
                << ": the penalty needs a positive factor, a positive time "
                   "step and a non-negative viscosity (got factor "
                << penalty_factor << ", time step " << time_step
                << ", viscosity " << viscosity << ")";
        throw transfer::InputError(message.str());
      }
    std::vector<double> result(characteristic_length.size());
    for (std::size_t c = 0; c < result.size(); ++c)
      result[c] = penalty_factor *
                  (1.0 / time_step + viscosity / (characteristic_length[c] *
                                                  characteristic_length[c]));
    return result;
  }

  double
  FictitiousDomainBody::update_multiplier(const double *fluid_velocity,
                                          const std::vector<double> &penalty)
  {
    double largest_violation = 0.0;
    for (std::size_t c = 0; c < chi.size(); ++c)
      {
        if (chi[c] == 0.0)
          continue;
        Vector violation;
        for (int d = 0; d < 3; ++d)
          violation[d] =
            fluid_velocity[3 * c + d] - solid_cell_velocity[3 * c + d];
        largest_violation = std::max(largest_violation, norm(violation));
        for (int d = 0; d < 3; ++d)
          lambda[3 * c + d] += penalty[c] * violation[d];
      }
    return largest_violation;
  }

  std::vector<double>
  FictitiousDomainBody::force_density() const
  {
    std::vector<double> result(lambda.size());
    for (std::size_t c = 0; c < chi.size(); ++c)
      for (int d = 0; d < 3; ++d)
        result[3 * c + d] = chi[c] * lambda[3 * c + d];
    return result;
  }

  Vector
  FictitiousDomainBody::total_force() const
  {
    Vector total{};
    for (std::size_t c = 0; c < chi.size(); ++c)
      for (int d = 0; d < 3; ++d)
        total[d] += chi[c] * lambda[3 * c + d] * volumes[c];
    return total;
  }

  Vector
  FictitiousDomainBody::total_torque() const
  {
    const int dim = reference_body.dim;
    Vector    centre;
    for (int d = 0; d < 3; ++d)
      centre[d] = motion.rotation_centre[d] + motion.velocity[d] * current_time;
    Vector total{};
    for (std::size_t c = 0; c < chi.size(); ++c)
      {
        if (chi[c] == 0.0)
          continue;
        Vector arm{};
        for (int d = 0; d < dim; ++d)
          arm[d] = centres[3 * c + d] - centre[d];
        const Vector moment =
          cross(arm, {lambda[3 * c], lambda[3 * c + 1], lambda[3 * c + 2]});
        for (int d = 0; d < 3; ++d)
          total[d] += chi[c] * volumes[c] * moment[d];
      }
    return total;
  }

  double
  FictitiousDomainBody::overlap_measure() const
  {
    return projection->overlap_measure();
  }
} // namespace fsci::fluid
