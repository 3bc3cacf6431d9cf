// The analytic fields of fsci-transfer, their exact degrees of freedom on a
// mesh, and L2 norms of the difference between a discrete field and the
// analytic one, by quadrature of high degree.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <array>
#include <string>
#include <vector>

namespace fsci::transfer::cli
{
  using Point = std::array<double, 3>;

  // SI, x in metres, L = 1 m; in 2D z = 0.
  //   smooth:   f = sin(2 pi x / L) cos(2 pi y / L) (1 + 0.5 z / L)
  //   linear:   f = 1 + 2x - 3y + 0.5z
  //   constant: f = 1
  enum class AnalyticField
  {
    smooth,
    linear,
    constant
  };

  // Throws InputError naming the option for an unknown name.
  AnalyticField
  parse_analytic_field(const std::string &name);
  const char *
  name_of(AnalyticField field);

  double
  evaluate(AnalyticField field, const Point &x);

  // Nodal degrees of freedom: the field at the nodes.
  std::vector<double>
  nodal_values(const FiniteElementMesh &mesh, AnalyticField field);

  // Cell-wise degrees of freedom: the exact mean of the field over each cell,
  // by quadrature over the cell's simplices (a fan over the polygon in 2D;
  // the vertex mean joined to a fan over each face in 3D).
  std::vector<double>
  cell_means(const PolyhedralMesh &mesh, AnalyticField field);

  // Squared L2 norms over part of a mesh: of the error f - f_h and of f, and
  // the measure of that part (0: the norms are over nothing).
  struct SquaredNorms
  {
    double error   = 0.0;
    double exact   = 0.0;
    double measure = 0.0;
  };

  // Nodal field `values` (P1/Q1): the integral over the cells whose nodes are
  // all in `node_covered`.
  SquaredNorms
  nodal_squared_norms(const FiniteElementMesh   &mesh,
                      const std::vector<double> &values,
                      const std::vector<bool>   &node_covered,
                      AnalyticField              field);

  // Cell-wise field `values`: sum over cells of weight_c * ∫_c (.)^2 (the
  // weight is the covered fraction of the cell, 0 for an uncovered cell).
  SquaredNorms
  cellwise_squared_norms(const PolyhedralMesh      &mesh,
                         const std::vector<double> &values,
                         const std::vector<double> &cell_weights,
                         AnalyticField              field);
} // namespace fsci::transfer::cli
