// The solver-independent half of the fictitious-domain momentum source: one
// immersed body seen from the fluid mesh. No OpenFOAM type appears here, so
// that the same logic serves the fvOption, the coupler and tests.
//
// Notation (per fluid cell c, kinematic form, i.e. the momentum equation
// divided by the fluid density rho):
//   chi_c      covered fraction |c ∩ body| / |c|      (L2 projection D / |c|)
//   u_s,c      projected body velocity (T v_s)_c       (L2 projection T)
//   lambda_c   Lagrange multiplier (force per mass that holds u = u_s)
//   r_c        penalty (1/s)
//
// The constraint u = u_s on the covered cells is enforced by the augmented
// Lagrangian of the momentum equation,
//   L(u, lambda) = ... + sum_c V_c chi_c [lambda_c . (u_c - u_s,c)
//                                         + r_c/2 |u_c - u_s,c|^2],
// whose stationarity in u adds the source
//   S_c = -chi_c lambda_c - r_c chi_c (u_c - u_s,c)
// to the right-hand side of the momentum equation, and whose Uzawa step in
// lambda is
//   lambda_c <- lambda_c + r_c (u_c - u_s,c)   where chi_c > 0.
// The update carries no chi factor: lambda is the multiplier of the
// chi-weighted inner product, so its gradient in that product is u - u_s
// itself; a chi factor would only slow the update in partly covered cells.
// The fixed point of the update is u = u_s in every covered cell, whatever r:
// the penalty only sets how fast the update converges, not the answer.
//
// Penalty scaling. r_c = alpha (1/dt + nu/h_c^2), h_c = |c|^(1/d): the first
// term is the inertia of the cell (rho/dt in dynamic units), the second the
// viscous coupling to its neighbours. With alpha = 1, r is of the size of the
// diagonal of the momentum matrix in the cell (1/dt + 2d nu/h^2 for the
// Laplacian on a uniform mesh), so one solve with the implicit part removes a
// fixed fraction of the constraint violation whatever dt and h, and the Uzawa
// steps remove the rest geometrically. Measured in
// tests/fictitious_domain (1/dt = 200, nu/h^2 = 1600, one outer iteration per
// step): max |u - u_s| is 5e-3 of the centreline velocity after 10 steps and
// 1e-8 after 300. alpha = 1 is the default a user can leave alone; a larger
// alpha converges faster per step at the price of a stiffer momentum matrix.
//
// Reaction. The fluid exerts on the body the force density chi_c lambda_c
// (per unit volume of cell, kinematic; times rho for a force), so the total
// force on the body is F = rho sum_c chi_c lambda_c V_c, evaluated right after
// an update, when lambda holds the whole constraint force of the last solve
// (its explicit part and the implicit r (u - u_s)).
#pragma once

#include "transfer_lib/mesh/mesh.hpp"
#include "transfer_lib/projection/l2_projection.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace fsci::fluid
{
  using Vector = std::array<double, 3>;

  // Rigid motion of a prescribed body relative to its mesh (the position at
  // t = 0): translation with a constant velocity and rotation with a constant
  // angular velocity about a centre that moves with the translation. In 2D
  // only rotation about z is possible (the x and y components must be zero).
  struct RigidMotion
  {
    Vector velocity{};         // m/s
    Vector rotation_centre{};  // at t = 0
    Vector angular_velocity{}; // rad/s

    bool
    is_fixed() const;
    // Where the material point at reference position `reference` is at time t.
    Vector
    position(const Vector &reference, double time) const;
    // Velocity of the material point that is at `current` at time t.
    Vector
    velocity_at(const Vector &current, double time) const;
  };

  class FictitiousDomainBody
  {
  public:
    // `body` is the body's mesh at t = 0 (e.g. from io::read_gmsh), `fluid`
    // the fluid cells (2D polygons for a one-cell-thick mesh) and
    // `cell_volumes` and `cell_centres` (3 coordinates per cell) the
    // solver's volume and centre of every fluid cell (in 2D the volume is
    // the polygon's area times the thickness), used for the total force and
    // torque.
    // Throws transfer::InputError (naming the body mesh) when the dimensions
    // differ, the motion is not planar in 2D, or the covered fraction leaves
    // [0, 1] (an overlapping or inverted body mesh). A body outside this
    // fluid mesh is legal (it may be another rank's part of the domain): the
    // caller checks the overlap summed over all ranks.
    FictitiousDomainBody(transfer::FiniteElementMesh     body,
                         RigidMotion                     motion,
                         const transfer::PolyhedralMesh &fluid,
                         std::vector<double>             cell_volumes,
                         std::vector<double>             cell_centres,
                         double                          time,
                         int                             threads = 1);

    // Moves the body to time t and recomputes chi and u_s; a fixed body is
    // left as it is.
    void
    move_to(double time);

    // lambda <- lambda + r (u - u_s) in every covered cell; `fluid_velocity`
    // holds 3 components per cell. Returns the largest |u - u_s| over the
    // covered cells before the update (the constraint residual).
    double
    update_multiplier(const double              *fluid_velocity,
                      const std::vector<double> &penalty);

    // r_c = alpha (1/dt + nu/h_c^2), see the top of this file.
    std::vector<double>
    penalty(double penalty_factor, double time_step, double viscosity) const;

    // chi_c lambda_c, 3 components per cell.
    std::vector<double>
    force_density() const;
    // sum_c chi_c lambda_c V_c (kinematic: times rho for a force).
    Vector
    total_force() const;
    // sum_c chi_c V_c (x_c - x_0) x lambda_c about the rotation centre x_0
    // (moved with the translation) at the body's current time; in 2D the
    // arms lie in the xy plane, so only the z component is non-zero.
    Vector
    total_torque() const;

    const std::vector<double> &
    covered_fraction() const
    {
      return chi;
    }
    // 3 components per cell (z = 0 in 2D); zero in uncovered cells.
    const std::vector<double> &
    solid_velocity() const
    {
      return solid_cell_velocity;
    }
    // 3 components per cell.
    const std::vector<double> &
    multiplier() const
    {
      return lambda;
    }
    const std::string &
    name() const
    {
      return reference_body.name;
    }
    // Measure of the overlap of the body and these fluid cells (area in 2D).
    double
    overlap_measure() const;

  private:
    void
    recompute_cell_data();
    std::vector<double>
    moved_points(double time) const;
    std::vector<double>
    nodal_velocities(const std::vector<double> &points, double time) const;

    transfer::FiniteElementMesh           reference_body;
    RigidMotion                           motion;
    std::vector<double>                   volumes;
    std::vector<double>                   centres;
    std::vector<double>                   characteristic_length;
    std::optional<transfer::L2Projection> projection;
    double                                current_time;
    std::vector<double>                   chi;
    std::vector<double>                   solid_cell_velocity;
    std::vector<double>                   lambda;
  };
} // namespace fsci::fluid
