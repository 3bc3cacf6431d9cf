#include "transfer_lib/projection/cell_functions.hpp"

#include "transfer_lib/geometry/clipping.hpp"

#include <cmath>
#include <stdexcept>

namespace fsci::transfer::internal
{
  namespace
  {
    // gmsh/VTK hexahedron node n sits at the reference corner with these
    // coordinate bits (x: bit 0, y: bit 1, z: bit 2).
    constexpr std::array<int, 8> hexahedron_bits{0, 1, 3, 2, 4, 5, 7, 6};

    // Reference basis of the non-simplex cells and its gradient with
    // respect to the reference coordinates xi.
    void
    reference_basis(CellType     type,
                    const Point &xi,
                    double      *values,
                    Point       *gradients)
    {
      switch (type)
        {
          case CellType::quadrilateral:
            {
              const double x = xi[0], y = xi[1];
              values[0]    = (1 - x) * (1 - y);
              values[1]    = x * (1 - y);
              values[2]    = x * y;
              values[3]    = (1 - x) * y;
              gradients[0] = {-(1 - y), -(1 - x), 0.0};
              gradients[1] = {1 - y, -x, 0.0};
              gradients[2] = {y, x, 0.0};
              gradients[3] = {-y, 1 - x, 0.0};
              return;
            }
          case CellType::hexahedron:
            for (int n = 0; n < 8; ++n)
              {
                double factor[3], derivative[3];
                for (int d = 0; d < 3; ++d)
                  {
                    const bool upper = (hexahedron_bits[n] >> d) & 1;
                    factor[d]        = upper ? xi[d] : 1.0 - xi[d];
                    derivative[d]    = upper ? 1.0 : -1.0;
                  }
                values[n]    = factor[0] * factor[1] * factor[2];
                gradients[n] = {derivative[0] * factor[1] * factor[2],
                                factor[0] * derivative[1] * factor[2],
                                factor[0] * factor[1] * derivative[2]};
              }
            return;
          case CellType::prism:
            {
              const double lambda[3] = {1.0 - xi[0] - xi[1], xi[0], xi[1]};
              const Point  lambda_gradient[3]   = {{-1.0, -1.0, 0.0},
                                                   {1.0, 0.0, 0.0},
                                                   {0.0, 1.0, 0.0}};
              const double height[2]            = {1.0 - xi[2], xi[2]};
              const double height_derivative[2] = {-1.0, 1.0};
              for (int level = 0; level < 2; ++level)
                for (int i = 0; i < 3; ++i)
                  {
                    const int n  = 3 * level + i;
                    values[n]    = lambda[i] * height[level];
                    gradients[n] = {lambda_gradient[i][0] * height[level],
                                    lambda_gradient[i][1] * height[level],
                                    lambda[i] * height_derivative[level]};
                  }
              return;
            }
          case CellType::triangle:
          case CellType::tetrahedron:
            break;
        }
      throw std::logic_error("reference_basis: simplices are affine");
    }

    // Solves the dim x dim system a x = b in place (Cramer's rule; the
    // systems are Jacobians of valid cells, far from singular).
    bool
    solve(int dim, const double a[3][3], const double b[3], double x[3])
    {
      if (dim == 2)
        {
          const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
          if (det == 0.0)
            return false;
          x[0] = (b[0] * a[1][1] - a[0][1] * b[1]) / det;
          x[1] = (a[0][0] * b[1] - b[0] * a[1][0]) / det;
          return true;
        }
      const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                         a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
      if (det == 0.0)
        return false;
      for (int column = 0; column < 3; ++column)
        {
          double m[3][3];
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
              m[r][c] = c == column ? b[r] : a[r][c];
          x[column] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
                      det;
        }
      return true;
    }

    // Cell map and its Jacobian (rows: physical coordinates, columns:
    // reference coordinates) at xi.
    void
    cell_map(CellType     type,
             int          dim,
             const Point *nodes,
             const Point &xi,
             Point       &x,
             double       jacobian[3][3],
             double      *values)
    {
      Point gradients[max_cell_nodes];
      reference_basis(type, xi, values, gradients);
      x = {0.0, 0.0, 0.0};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          jacobian[r][c] = 0.0;
      for (int n = 0; n < nodes_per_cell(type); ++n)
        for (int r = 0; r < dim; ++r)
          {
            x[r] += values[n] * nodes[n][r];
            for (int c = 0; c < dim; ++c)
              jacobian[r][c] += nodes[n][r] * gradients[n][c];
          }
    }

    // Reference coordinates of the physical point x: the linearised inverse,
    // exact for affine maps, then Newton's method, which converges in a few
    // steps from there on the moderately distorted cells that validation
    // accepts.
    Point
    inverse_map(CellType                    type,
                int                         dim,
                const Point                *nodes,
                const CellMapLinearisation &linearisation,
                const Point                &x)
    {
      Point xi = linearisation.reference_centre;
      for (int r = 0; r < dim; ++r)
        for (int c = 0; c < dim; ++c)
          xi[r] += linearisation.inverse_jacobian[r][c] *
                   (x[c] - linearisation.mapped_centre[c]);
      if (linearisation.affine)
        return xi;
      double values[max_cell_nodes];
      for (int iteration = 0; iteration < 30; ++iteration)
        {
          Point  mapped;
          double jacobian[3][3];
          cell_map(type, dim, nodes, xi, mapped, jacobian, values);
          const double residual[3] = {mapped[0] - x[0],
                                      mapped[1] - x[1],
                                      mapped[2] - x[2]};
          double       step[3]     = {0.0, 0.0, 0.0};
          if (!solve(dim, jacobian, residual, step))
            break;
          double largest = 0.0;
          for (int d = 0; d < dim; ++d)
            {
              xi[d] -= step[d];
              largest = std::max(largest, std::abs(step[d]));
            }
          // Quadratic convergence: after a step of 1e-13 the error is at
          // round-off.
          if (largest < 1e-13)
            break;
        }
      return xi;
    }

    // Reference coordinates of the nodes.
    Point
    reference_node(CellType type, int n)
    {
      switch (type)
        {
          case CellType::quadrilateral:
            {
              constexpr double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
              return {corners[n][0], corners[n][1], 0.0};
            }
          case CellType::hexahedron:
            return {double(hexahedron_bits[n] & 1),
                    double((hexahedron_bits[n] >> 1) & 1),
                    double((hexahedron_bits[n] >> 2) & 1)};
          case CellType::prism:
            {
              constexpr double corners[3][2] = {{0, 0}, {1, 0}, {0, 1}};
              return {corners[n % 3][0], corners[n % 3][1], double(n / 3)};
            }
          case CellType::triangle:
          case CellType::tetrahedron:
            break;
        }
      throw std::logic_error("reference_node: simplices are affine");
    }

    // Three-point Gauss rule on [0, 1] (exact to degree 5).
    constexpr double gauss_offset = 0.38729833462074168852; // sqrt(3/5)/2
    constexpr std::array<double, 3> gauss_points{0.5 - gauss_offset,
                                                 0.5,
                                                 0.5 + gauss_offset};
    constexpr std::array<double, 3> gauss_weights{5.0 / 18.0,
                                                  8.0 / 18.0,
                                                  5.0 / 18.0};

    double
    determinant(int dim, const double a[3][3])
    {
      if (dim == 2)
        return a[0][0] * a[1][1] - a[0][1] * a[1][0];
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
             a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    }
  } // namespace

  CellMapLinearisation
  linearise(CellType type, const Point *nodes)
  {
    const int            dim = dimension_of(type);
    CellMapLinearisation linearisation;
    linearisation.reference_centre = type == CellType::prism ?
                                       Point{1.0 / 3.0, 1.0 / 3.0, 0.5} :
                                       Point{0.5, 0.5, dim == 3 ? 0.5 : 0.0};
    double jacobian[3][3];
    double values[max_cell_nodes];
    cell_map(type,
             dim,
             nodes,
             linearisation.reference_centre,
             linearisation.mapped_centre,
             jacobian,
             values);
    // Inverse Jacobian, column by column.
    for (int c = 0; c < dim; ++c)
      {
        double unit[3]   = {0.0, 0.0, 0.0};
        double column[3] = {0.0, 0.0, 0.0};
        unit[c]          = 1.0;
        solve(dim, jacobian, unit, column);
        for (int r = 0; r < dim; ++r)
          linearisation.inverse_jacobian[r][c] = column[r];
      }
    // Affine if every node lies where the linearisation puts it.
    double size = 0.0, deviation = 0.0;
    for (int n = 0; n < nodes_per_cell(type); ++n)
      {
        const Point xi = reference_node(type, n);
        for (int r = 0; r < dim; ++r)
          {
            double predicted = linearisation.mapped_centre[r];
            for (int c = 0; c < dim; ++c)
              predicted +=
                jacobian[r][c] * (xi[c] - linearisation.reference_centre[c]);
            deviation = std::max(deviation, std::abs(predicted - nodes[n][r]));
            size =
              std::max(size,
                       std::abs(nodes[n][r] - linearisation.mapped_centre[r]));
          }
      }
    linearisation.affine = deviation <= 1e-13 * size;
    return linearisation;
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
    const int dim                                  = dimension_of(type);
    const int n                                    = nodes_per_cell(type);
    double    mass[max_cell_nodes][max_cell_nodes] = {};
    if (!split.exact)
      {
        const int  degree = 2 * polynomial_degree(type);
        const auto rule   = dim == 2 ? geometry::triangle_quadrature(degree) :
                                       geometry::tetrahedron_quadrature(degree);
        const auto linearisation = linearise(type, nodes);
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
                const Point xi =
                  inverse_map(type, dim, nodes, linearisation, x);
                double values[max_cell_nodes];
                Point  gradients[max_cell_nodes];
                reference_basis(type, xi, values, gradients);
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
            Point  x;
            double jacobian[3][3];
            double values[max_cell_nodes];
            cell_map(type, dim, nodes, xi, x, jacobian, values);
            const double factor = weight * determinant(dim, jacobian);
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
    const Point xi = inverse_map(type, dim, nodes.data(), linearisation, x);
    double      basis[max_cell_nodes];
    Point       gradients[max_cell_nodes];
    reference_basis(type, xi, basis, gradients);
    if (dual == nullptr)
      {
        for (int i = 0; i < n_functions; ++i)
          values[i] = basis[i];
        return;
      }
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
            auto cross = [](const Point &u, const Point &v) {
              return Point{u[1] * v[2] - u[2] * v[1],
                           u[2] * v[0] - u[0] * v[2],
                           u[0] * v[1] - u[1] * v[0]};
            };
            const Point  e12 = cross(edges[1], edges[2]);
            const double det = edges[0][0] * e12[0] + edges[0][1] * e12[1] +
                               edges[0][2] * e12[2];
            const Point e20 = cross(edges[2], edges[0]);
            const Point e01 = cross(edges[0], edges[1]);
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
    for (int n = 0; n < functions.n_functions; ++n)
      functions.nodes[n] = nodes[n];
    functions.linearisation = linearise(type, nodes);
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
