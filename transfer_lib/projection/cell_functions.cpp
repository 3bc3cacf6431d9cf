#include "transfer_lib/projection/cell_functions.hpp"

#include "transfer_lib/geometry/clipping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsci::transfer::internal
{
  namespace
  {
    // gmsh/VTK hexahedron node n sits at the reference corner with these
    // coordinate bits (x: bit 0, y: bit 1, z: bit 2).
    constexpr std::array<int, 8> hexahedron_bits{0, 1, 3, 2, 4, 5, 7, 6};

    // Reference basis of the non-simplex cells, without the gradient: the
    // hot path of the quadrature on Q1 cells.
    void
    reference_values(CellType type, const Point &xi, double *values)
    {
      switch (type)
        {
          case CellType::quadrilateral:
            values[0] = (1 - xi[0]) * (1 - xi[1]);
            values[1] = xi[0] * (1 - xi[1]);
            values[2] = xi[0] * xi[1];
            values[3] = (1 - xi[0]) * xi[1];
            return;
          case CellType::hexahedron:
            {
              const double lower[3]  = {1 - xi[0], 1 - xi[1], 1 - xi[2]};
              const double bottom[4] = {lower[0] * lower[1],
                                        xi[0] * lower[1],
                                        xi[0] * xi[1],
                                        lower[0] * xi[1]};
              for (int n = 0; n < 4; ++n)
                {
                  values[n]     = bottom[n] * lower[2];
                  values[n + 4] = bottom[n] * xi[2];
                }
              return;
            }
          case CellType::prism:
            {
              const double lambda[3] = {1.0 - xi[0] - xi[1], xi[0], xi[1]};
              for (int i = 0; i < 3; ++i)
                {
                  values[i]     = lambda[i] * (1.0 - xi[2]);
                  values[i + 3] = lambda[i] * xi[2];
                }
              return;
            }
          case CellType::triangle:
          case CellType::tetrahedron:
            break;
        }
      throw std::logic_error("reference_values: simplices are affine");
    }

    // The cell map in monomial form (see CellMap) and its Jacobian, given by
    // its columns (derivatives with respect to each reference coordinate).
    void
    evaluate_map(const CellMap &map, const Point &xi, Point &x, Point *columns)
    {
      const auto  &c = map.monomials;
      const double X = xi[0], Y = xi[1], Z = xi[2];
      for (int d = 0; d < 3; ++d)
        {
          x[d] = c[0][d] + c[1][d] * X + c[2][d] * Y + c[4][d] * Z +
                 c[3][d] * X * Y + c[5][d] * X * Z + c[6][d] * Y * Z +
                 c[7][d] * X * Y * Z;
          columns[0][d] = c[1][d] + c[3][d] * Y + c[5][d] * Z + c[7][d] * Y * Z;
          columns[1][d] = c[2][d] + c[3][d] * X + c[6][d] * Z + c[7][d] * X * Z;
          columns[2][d] = c[4][d] + c[5][d] * X + c[6][d] * Y + c[7][d] * X * Y;
        }
    }

    using geometry::cross;
    using geometry::dot;

    double
    determinant(int dim, const Point *columns)
    {
      if (dim == 2)
        return columns[0][0] * columns[1][1] - columns[0][1] * columns[1][0];
      return dot(columns[0], cross(columns[1], columns[2]));
    }

    // Rows of the inverse of the matrix with the given columns (the
    // Jacobians of valid cells are far from singular).
    void
    inverse_rows(int dim, const Point *columns, Point *rows)
    {
      const double inverse = 1.0 / determinant(dim, columns);
      if (dim == 2)
        {
          rows[0] = {columns[1][1] * inverse, -columns[1][0] * inverse, 0.0};
          rows[1] = {-columns[0][1] * inverse, columns[0][0] * inverse, 0.0};
          rows[2] = {0.0, 0.0, 0.0};
          return;
        }
      rows[0] = cross(columns[1], columns[2]);
      rows[1] = cross(columns[2], columns[0]);
      rows[2] = cross(columns[0], columns[1]);
      for (int r = 0; r < 3; ++r)
        for (int d = 0; d < 3; ++d)
          rows[r][d] *= inverse;
    }

    // Reference coordinates of the physical point x: the linearised inverse,
    // exact for affine maps, then Newton's method, which converges in a few
    // steps from there on the moderately distorted cells that validation
    // accepts.
    Point
    inverse_map(const CellMap &map, const Point &x)
    {
      Point xi = map.reference_centre;
      for (int r = 0; r < map.dim; ++r)
        xi[r] += dot(map.inverse_jacobian[r],
                     {x[0] - map.mapped_centre[0],
                      x[1] - map.mapped_centre[1],
                      x[2] - map.mapped_centre[2]});
      if (map.affine)
        return xi;
      for (int iteration = 0; iteration < 30; ++iteration)
        {
          Point mapped, columns[3], rows[3];
          evaluate_map(map, xi, mapped, columns);
          inverse_rows(map.dim, columns, rows);
          const Point residual{mapped[0] - x[0],
                               mapped[1] - x[1],
                               mapped[2] - x[2]};
          double      largest = 0.0;
          for (int d = 0; d < map.dim; ++d)
            {
              const double step = dot(rows[d], residual);
              xi[d] -= step;
              largest = std::max(largest, std::abs(step));
            }
          // Quadratic convergence: the error after a step s is of the order
          // of s^2 times the cell's distortion, round-off for s < 1e-8.
          if (!(largest >= 1e-8))
            break;
        }
      return xi;
    }

    // Three-point Gauss rule on [0, 1] (exact to degree 5).
    constexpr double gauss_offset = 0.38729833462074168852; // sqrt(3/5)/2
    constexpr std::array<double, 3> gauss_points{0.5 - gauss_offset,
                                                 0.5,
                                                 0.5 + gauss_offset};
    constexpr std::array<double, 3> gauss_weights{5.0 / 18.0,
                                                  8.0 / 18.0,
                                                  5.0 / 18.0};
  } // namespace

  CellMap
  make_cell_map(CellType type, const Point *nodes)
  {
    CellMap map;
    map.dim = dimension_of(type);
    auto &c = map.monomials;
    if (type == CellType::prism)
      {
        // sum_i lambda_i(xi, eta) (X_i + zeta (X_{i+3} - X_i)), with
        // lambda = (1 - xi - eta, xi, eta).
        for (int d = 0; d < 3; ++d)
          {
            const double rise[3] = {nodes[3][d] - nodes[0][d],
                                    nodes[4][d] - nodes[1][d],
                                    nodes[5][d] - nodes[2][d]};
            c[0][d]              = nodes[0][d];
            c[1][d]              = nodes[1][d] - nodes[0][d];
            c[2][d]              = nodes[2][d] - nodes[0][d];
            c[4][d]              = rise[0];
            c[5][d]              = rise[1] - rise[0];
            c[6][d]              = rise[2] - rise[0];
          }
      }
    else
      {
        // Tensor-product cells: node n sits at the reference corner with the
        // coordinate bits b_n, and the coefficient of the monomial of the
        // coordinates in S is sum over b_n within S of
        // (-1)^(|S| - |b_n|) X_n.
        constexpr std::array<int, 4> quadrilateral_bits{0, 1, 3, 2};
        const int                    n = nodes_per_cell(type);
        for (int subset = 0; subset < (map.dim == 2 ? 4 : 8); ++subset)
          for (int node = 0; node < n; ++node)
            {
              const int bits = type == CellType::hexahedron ?
                                 hexahedron_bits[node] :
                                 quadrilateral_bits[node];
              if ((bits & ~subset) != 0)
                continue;
              const int sign =
                (__builtin_popcount(subset) - __builtin_popcount(bits)) % 2 ?
                  -1 :
                  1;
              for (int d = 0; d < 3; ++d)
                c[subset][d] += sign * nodes[node][d];
            }
      }
    map.reference_centre = type == CellType::prism ?
                             Point{1.0 / 3.0, 1.0 / 3.0, 0.5} :
                             Point{0.5, 0.5, map.dim == 3 ? 0.5 : 0.0};
    Point columns[3];
    evaluate_map(map, map.reference_centre, map.mapped_centre, columns);
    Point rows[3];
    inverse_rows(map.dim, columns, rows);
    for (int r = 0; r < 3; ++r)
      map.inverse_jacobian[r] = rows[r];
    // Affine when the bilinear and trilinear terms vanish (relative to the
    // size of the cell).
    double size = 0.0, nonlinear = 0.0;
    for (int d = 0; d < 3; ++d)
      {
        size = std::max(
          {size, std::abs(c[1][d]), std::abs(c[2][d]), std::abs(c[4][d])});
        nonlinear = std::max({nonlinear,
                              std::abs(c[3][d]),
                              std::abs(c[5][d]),
                              std::abs(c[6][d]),
                              std::abs(c[7][d])});
      }
    map.affine = nonlinear <= 1e-14 * size;
    return map;
  }

  int
  polynomial_degree(CellType type)
  {
    switch (type)
      {
        case CellType::triangle:
        case CellType::tetrahedron:
          return 1;
        case CellType::quadrilateral:
        case CellType::prism:
          return 2;
        case CellType::hexahedron:
          return 3;
      }
    throw std::logic_error("unknown cell type");
  }

  DualCoefficients
  dual_coefficients(CellType                 type,
                    const Point             *nodes,
                    const CellDecomposition &split)
  {
    const int  dim                                  = dimension_of(type);
    const int  n                                    = nodes_per_cell(type);
    double     mass[max_cell_nodes][max_cell_nodes] = {};
    const auto map = make_cell_map(type, nodes);
    if (!split.exact)
      {
        const int  degree = 2 * polynomial_degree(type);
        const auto rule   = dim == 2 ? geometry::triangle_quadrature(degree) :
                                       geometry::tetrahedron_quadrature(degree);
        for (int s = 0; s < split.n_simplices; ++s)
          {
            Point corners[4];
            for (int v = 0; v <= dim; ++v)
              corners[v] = nodes[split.simplices[s][v]];
            const double measure =
              dim == 2 ? geometry::signed_area({corners[0][0], corners[0][1]},
                                               {corners[1][0], corners[1][1]},
                                               {corners[2][0], corners[2][1]}) :
                         geometry::signed_volume(corners[0],
                                                 corners[1],
                                                 corners[2],
                                                 corners[3]);
            for (int q = 0; q < rule.n_points; ++q)
              {
                Point x{0.0, 0.0, 0.0};
                for (int v = 0; v <= dim; ++v)
                  for (int d = 0; d < dim; ++d)
                    x[d] += rule.barycentric[q * (dim + 1) + v] * corners[v][d];
                const Point xi = inverse_map(map, x);
                double      values[max_cell_nodes];
                reference_values(type, xi, values);
                const double weight = rule.weights[q] * measure;
                for (int i = 0; i < n; ++i)
                  for (int j = 0; j < n; ++j)
                    mass[i][j] += weight * values[i] * values[j];
              }
          }
      }
    // Otherwise the element mass matrix with a tensor Gauss rule, exact
    // because phi_i phi_j det(J) has degree at most 4 in each reference
    // coordinate (on the prism's triangle, after the collapse to the square,
    // also at most 4 in each of the two).
    for (int a = 0; a < (split.exact ? 3 : 0); ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < (dim == 3 ? 3 : 1); ++c)
          {
            Point  xi{gauss_points[a],
                     gauss_points[b],
                     dim == 3 ? gauss_points[c] : 0.0};
            double weight = gauss_weights[a] * gauss_weights[b] *
                            (dim == 3 ? gauss_weights[c] : 1.0);
            if (type == CellType::prism)
              {
                // Collapsed coordinates: (u, v) in the square to the
                // triangle (u, v (1 - u)), Jacobian 1 - u.
                xi[1] = gauss_points[b] * (1.0 - gauss_points[a]);
                weight *= 1.0 - gauss_points[a];
              }
            Point  x, columns[3];
            double values[max_cell_nodes];
            evaluate_map(map, xi, x, columns);
            reference_values(type, xi, values);
            const double factor = weight * determinant(dim, columns);
            for (int i = 0; i < n; ++i)
              for (int j = 0; j < n; ++j)
                mass[i][j] += factor * values[i] * values[j];
          }
    // coefficients = D M^{-1}: Gauss-Jordan elimination of [M | D] on the
    // symmetric positive definite M, giving M^{-1} D = (D M^{-1})^T.
    double augmented[max_cell_nodes][2 * max_cell_nodes] = {};
    for (int i = 0; i < n; ++i)
      {
        double row_sum = 0.0;
        for (int j = 0; j < n; ++j)
          {
            augmented[i][j] = mass[i][j];
            row_sum += mass[i][j];
          }
        augmented[i][n + i] = row_sum;
      }
    for (int pivot = 0; pivot < n; ++pivot)
      {
        const double scale = 1.0 / augmented[pivot][pivot];
        for (int c = 0; c < 2 * n; ++c)
          augmented[pivot][c] *= scale;
        for (int r = 0; r < n; ++r)
          if (r != pivot)
            {
              const double factor = augmented[r][pivot];
              for (int c = 0; c < 2 * n; ++c)
                augmented[r][c] -= factor * augmented[pivot][c];
            }
      }
    DualCoefficients coefficients{};
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < n; ++l)
        coefficients[i * max_cell_nodes + l] = augmented[l][n + i];
    return coefficients;
  }

  void
  CellFunctions::evaluate(const Point &x, double *values) const
  {
    if (affine)
      {
        for (int i = 0; i < n_functions; ++i)
          values[i] = constant[i] + gradient[i][0] * x[0] +
                      gradient[i][1] * x[1] + gradient[i][2] * x[2];
        return;
      }
    const Point xi = inverse_map(map, x);
    if (dual == nullptr)
      {
        reference_values(type, xi, values);
        return;
      }
    double basis[max_cell_nodes];
    reference_values(type, xi, basis);
    for (int i = 0; i < n_functions; ++i)
      {
        double sum = 0.0;
        for (int l = 0; l < n_functions; ++l)
          sum += (*dual)[i * max_cell_nodes + l] * basis[l];
        values[i] = sum;
      }
  }

  CellFunctions
  constant_function()
  {
    CellFunctions functions;
    functions.n_functions = 1;
    functions.degree      = 0;
    functions.constant[0] = 1.0;
    return functions;
  }

  CellFunctions
  nodal_functions(CellType                type,
                  int                     dim,
                  const Point            *nodes,
                  bool                    dual_basis,
                  const DualCoefficients *dual)
  {
    CellFunctions functions;
    functions.n_functions = nodes_per_cell(type);
    functions.type        = type;
    functions.dim         = dim;
    if (type == CellType::triangle || type == CellType::tetrahedron)
      {
        // Barycentric coordinates: lambda_k (k >= 1) is row k - 1 of the
        // inverse of the edge matrix (columns e_k = nodes[k] - nodes[0])
        // applied to x - nodes[0]; the rows of the inverse are the
        // cross products of the other edges over the determinant.
        Point edges[3] = {};
        for (int k = 0; k < dim; ++k)
          for (int d = 0; d < 3; ++d)
            edges[k][d] = nodes[k + 1][d] - nodes[0][d];
        Point rows[3] = {};
        if (dim == 2)
          {
            const double det =
              edges[0][0] * edges[1][1] - edges[0][1] * edges[1][0];
            rows[0] = {edges[1][1] / det, -edges[1][0] / det, 0.0};
            rows[1] = {-edges[0][1] / det, edges[0][0] / det, 0.0};
          }
        else
          {
            const Point  e12 = cross(edges[1], edges[2]);
            const double det = dot(edges[0], e12);
            const Point  e20 = cross(edges[2], edges[0]);
            const Point  e01 = cross(edges[0], edges[1]);
            for (int d = 0; d < 3; ++d)
              {
                rows[0][d] = e12[d] / det;
                rows[1][d] = e20[d] / det;
                rows[2][d] = e01[d] / det;
              }
          }
        Point sum_gradient{0.0, 0.0, 0.0};
        for (int k = 0; k < dim; ++k)
          {
            const Point &row          = rows[k];
            functions.gradient[k + 1] = row;
            functions.constant[k + 1] =
              -(row[0] * nodes[0][0] + row[1] * nodes[0][1] +
                row[2] * nodes[0][2]);
            for (int d = 0; d < 3; ++d)
              sum_gradient[d] += row[d];
          }
        double sum_constant = 0.0;
        for (int k = 1; k <= dim; ++k)
          sum_constant += functions.constant[k];
        functions.gradient[0] = {-sum_gradient[0],
                                 -sum_gradient[1],
                                 -sum_gradient[2]};
        functions.constant[0] = 1.0 - sum_constant;
        functions.degree      = 1;
        if (dual_basis)
          for (int i = 0; i <= dim; ++i)
            {
              // psi_i = (d + 2) lambda_i - 1.
              functions.constant[i] = (dim + 2) * functions.constant[i] - 1.0;
              for (int d = 0; d < 3; ++d)
                functions.gradient[i][d] *= dim + 2;
            }
        return functions;
      }
    functions.affine = false;
    functions.degree = polynomial_degree(type);
    functions.map    = make_cell_map(type, nodes);
    if (dual_basis)
      {
        if (dual == nullptr)
          throw std::logic_error(
            "nodal_functions: dual basis without coefficients");
        functions.dual = dual;
      }
    return functions;
  }
} // namespace fsci::transfer::internal
