#include "transfer_lib/cli/discrete_fields.hpp"

#include "transfer_lib/geometry/clipping.hpp"

#include <algorithm>
#include <cmath>

namespace fsci::transfer::cli
{
  namespace
  {
    // Degree of every quadrature here. Degree 6 integrates the square of the
    // smooth field to 1e-5 relative on cells of a third of its wave length
    // (the coarsest fixtures) and far better on finer cells (the error goes
    // as h^7), at half the points of degree 8 (80 instead of 150 per
    // tetrahedron).
    constexpr int quadrature_degree = 6;

    // Reference cells with the gmsh/VTK node numbering of mesh.hpp.
    const std::vector<Point> &
    reference_nodes(CellType type)
    {
      static const std::vector<Point> triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
      static const std::vector<Point> quadrilateral{{0, 0, 0},
                                                    {1, 0, 0},
                                                    {1, 1, 0},
                                                    {0, 1, 0}};
      static const std::vector<Point> tetrahedron{{0, 0, 0},
                                                  {1, 0, 0},
                                                  {0, 1, 0},
                                                  {0, 0, 1}};
      static const std::vector<Point> hexahedron{{0, 0, 0},
                                                 {1, 0, 0},
                                                 {1, 1, 0},
                                                 {0, 1, 0},
                                                 {0, 0, 1},
                                                 {1, 0, 1},
                                                 {1, 1, 1},
                                                 {0, 1, 1}};
      static const std::vector<Point> prism{
        {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
      switch (type)
        {
          case CellType::triangle:
            return triangle;
          case CellType::quadrilateral:
            return quadrilateral;
          case CellType::tetrahedron:
            return tetrahedron;
          case CellType::hexahedron:
            return hexahedron;
          case CellType::prism:
            return prism;
        }
      throw std::logic_error("unknown cell type");
    }

    // A split of each reference cell into simplices (local node numbers):
    // any split will do for quadrature; the hexahedron's is the Kuhn split
    // around the diagonal 0-6, the prism's the standard three tetrahedra.
    // Triangles use the first three entries.
    const std::vector<std::array<int, 4>> &
    reference_simplices(CellType type)
    {
      static const std::vector<std::array<int, 4>> triangle{{0, 1, 2, 0}};
      static const std::vector<std::array<int, 4>> quadrilateral{{0, 1, 2, 0},
                                                                 {0, 2, 3, 0}};
      static const std::vector<std::array<int, 4>> tetrahedron{{0, 1, 2, 3}};
      static const std::vector<std::array<int, 4>> hexahedron{{0, 1, 2, 6},
                                                              {0, 1, 5, 6},
                                                              {0, 3, 2, 6},
                                                              {0, 3, 7, 6},
                                                              {0, 4, 5, 6},
                                                              {0, 4, 7, 6}};
      static const std::vector<std::array<int, 4>> prism{{0, 1, 2, 3},
                                                         {1, 2, 3, 4},
                                                         {2, 3, 4, 5}};
      switch (type)
        {
          case CellType::triangle:
            return triangle;
          case CellType::quadrilateral:
            return quadrilateral;
          case CellType::tetrahedron:
            return tetrahedron;
          case CellType::hexahedron:
            return hexahedron;
          case CellType::prism:
            return prism;
        }
      throw std::logic_error("unknown cell type");
    }

    // P1/Q1 shape functions on the reference cell and their gradients.
    void
    reference_shape(CellType     type,
                    const Point &xi,
                    double      *phi,
                    Point       *gradient)
    {
      const double x = xi[0], y = xi[1], z = xi[2];
      switch (type)
        {
          case CellType::triangle:
            phi[0] = 1 - x - y, gradient[0] = {-1, -1, 0};
            phi[1] = x, gradient[1] = {1, 0, 0};
            phi[2] = y, gradient[2] = {0, 1, 0};
            return;
          case CellType::tetrahedron:
            phi[0] = 1 - x - y - z, gradient[0] = {-1, -1, -1};
            phi[1] = x, gradient[1] = {1, 0, 0};
            phi[2] = y, gradient[2] = {0, 1, 0};
            phi[3] = z, gradient[3] = {0, 0, 1};
            return;
          case CellType::quadrilateral:
          case CellType::hexahedron:
            {
              // Tensor products of the 1D hat functions 1 - t and t.
              const auto &nodes = reference_nodes(type);
              const int   dim   = type == CellType::quadrilateral ? 2 : 3;
              for (std::size_t k = 0; k < nodes.size(); ++k)
                {
                  std::array<double, 3> factor{1, 1, 1}, slope{0, 0, 0};
                  for (int d = 0; d < dim; ++d)
                    {
                      factor[d] = nodes[k][d] == 1 ? xi[d] : 1 - xi[d];
                      slope[d]  = nodes[k][d] == 1 ? 1 : -1;
                    }
                  phi[k]      = factor[0] * factor[1] * factor[2];
                  gradient[k] = {slope[0] * factor[1] * factor[2],
                                 factor[0] * slope[1] * factor[2],
                                 dim == 3 ? factor[0] * factor[1] * slope[2] :
                                            0.0};
                }
              return;
            }
          case CellType::prism:
            {
              const std::array<double, 3> triangle{1 - x - y, x, y};
              const std::array<Point, 3>  triangle_gradient{Point{-1, -1, 0},
                                                           Point{1, 0, 0},
                                                           Point{0, 1, 0}};
              for (int layer = 0; layer < 2; ++layer)
                {
                  const double height       = layer == 0 ? 1 - z : z;
                  const double height_slope = layer == 0 ? -1 : 1;
                  for (int k = 0; k < 3; ++k)
                    {
                      phi[3 * layer + k]      = triangle[k] * height;
                      gradient[3 * layer + k] = {triangle_gradient[k][0] *
                                                   height,
                                                 triangle_gradient[k][1] *
                                                   height,
                                                 triangle[k] * height_slope};
                    }
                }
              return;
            }
        }
    }

    double
    determinant(const std::array<Point, 3> &jacobian, int dim)
    {
      const auto &j = jacobian;
      if (dim == 2)
        return j[0][0] * j[1][1] - j[0][1] * j[1][0];
      return geometry::dot(j[0], geometry::cross(j[1], j[2]));
    }

    double
    simplex_measure(const Point *vertices, int dim)
    {
      if (dim == 2)
        return std::abs(
          geometry::signed_area({vertices[0][0], vertices[0][1]},
                                {vertices[1][0], vertices[1][1]},
                                {vertices[2][0], vertices[2][1]}));
      return std::abs(geometry::signed_volume(
        vertices[0], vertices[1], vertices[2], vertices[3]));
    }

    geometry::SimplexQuadrature
    simplex_quadrature(int dim)
    {
      return dim == 2 ? geometry::triangle_quadrature(quadrature_degree) :
                        geometry::tetrahedron_quadrature(quadrature_degree);
    }

    // Calls callback(x, weight) for the quadrature points of a simplex.
    template <typename Callback>
    void
    for_each_point_of_simplex(const Point                       *vertices,
                              int                                dim,
                              const geometry::SimplexQuadrature &rule,
                              Callback                         &&callback)
    {
      const double measure = simplex_measure(vertices, dim);
      for (int q = 0; q < rule.n_points; ++q)
        {
          Point x{0, 0, 0};
          for (int v = 0; v <= dim; ++v)
            for (int d = 0; d < 3; ++d)
              x[d] += rule.barycentric[(dim + 1) * q + v] * vertices[v][d];
          callback(x, rule.weights[q] * measure);
        }
    }

    Point
    point_of(const std::vector<double> &points, int dim, Index index)
    {
      Point p{0, 0, 0};
      for (int d = 0; d < dim; ++d)
        p[d] = points[static_cast<std::size_t>(dim) * index + d];
      return p;
    }

    // Calls callback(x, weight) for quadrature points covering a polyhedral
    // cell (sub-simplices as described in the header).
    template <typename Callback>
    void
    for_each_point_of_cell(const PolyhedralMesh              &mesh,
                           Index                              cell,
                           const geometry::SimplexQuadrature &rule,
                           Callback                         &&callback)
    {
      const int dim = mesh.dim;
      if (dim == 2)
        {
          const Index *loop =
            mesh.cell_vertices.data() + mesh.cell_offsets[cell];
          const Index n = mesh.cell_offsets[cell + 1] - mesh.cell_offsets[cell];
          for (Index k = 1; k + 1 < n; ++k)
            {
              const Point triangle[3] = {point_of(mesh.points, 2, loop[0]),
                                         point_of(mesh.points, 2, loop[k]),
                                         point_of(mesh.points, 2, loop[k + 1])};
              for_each_point_of_simplex(triangle, 2, rule, callback);
            }
          return;
        }
      std::vector<Index> vertices;
      for (Index f = mesh.cell_offsets[cell]; f < mesh.cell_offsets[cell + 1];
           ++f)
        {
          const Index face = mesh.cell_faces[f];
          vertices.insert(vertices.end(),
                          mesh.face_vertices.begin() + mesh.face_offsets[face],
                          mesh.face_vertices.begin() +
                            mesh.face_offsets[face + 1]);
        }
      std::sort(vertices.begin(), vertices.end());
      vertices.erase(std::unique(vertices.begin(), vertices.end()),
                     vertices.end());
      Point centre{0, 0, 0};
      for (const Index v : vertices)
        for (int d = 0; d < 3; ++d)
          centre[d] += mesh.points[3 * v + d] / vertices.size();
      for (Index f = mesh.cell_offsets[cell]; f < mesh.cell_offsets[cell + 1];
           ++f)
        {
          const Index  face = mesh.cell_faces[f];
          const Index *loop =
            mesh.face_vertices.data() + mesh.face_offsets[face];
          const Index n = mesh.face_offsets[face + 1] - mesh.face_offsets[face];
          for (Index k = 1; k + 1 < n; ++k)
            {
              const Point tetrahedron[4] = {centre,
                                            point_of(mesh.points, 3, loop[0]),
                                            point_of(mesh.points, 3, loop[k]),
                                            point_of(mesh.points,
                                                     3,
                                                     loop[k + 1])};
              for_each_point_of_simplex(tetrahedron, 3, rule, callback);
            }
        }
    }
  } // namespace

  AnalyticField
  parse_analytic_field(const std::string &name)
  {
    for (const AnalyticField field : {AnalyticField::smooth,
                                      AnalyticField::linear,
                                      AnalyticField::constant})
      if (name == name_of(field))
        return field;
    throw InputError("--field: unknown field '" + name +
                     "' (smooth, linear or constant)");
  }

  const char *
  name_of(AnalyticField field)
  {
    switch (field)
      {
        case AnalyticField::smooth:
          return "smooth";
        case AnalyticField::linear:
          return "linear";
        case AnalyticField::constant:
          return "constant";
      }
    return "";
  }

  double
  evaluate(AnalyticField field, const Point &x)
  {
    constexpr double length = 1.0;
    constexpr double two_pi = 2 * M_PI;
    switch (field)
      {
        case AnalyticField::smooth:
          return std::sin(two_pi * x[0] / length) *
                 std::cos(two_pi * x[1] / length) * (1 + 0.5 * x[2] / length);
        case AnalyticField::linear:
          return 1 + 2 * x[0] - 3 * x[1] + 0.5 * x[2];
        case AnalyticField::constant:
          return 1.0;
      }
    return 0.0;
  }

  std::vector<double>
  nodal_values(const FiniteElementMesh &mesh, AnalyticField field)
  {
    std::vector<double> values(mesh.n_nodes());
    for (Index node = 0; node < mesh.n_nodes(); ++node)
      values[node] = evaluate(field, point_of(mesh.points, mesh.dim, node));
    return values;
  }

  std::vector<double>
  cell_means(const PolyhedralMesh &mesh, AnalyticField field)
  {
    const auto          rule = simplex_quadrature(mesh.dim);
    std::vector<double> means(mesh.n_cells());
#pragma omp parallel for schedule(static)
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        double integral = 0, measure = 0;
        for_each_point_of_cell(mesh, cell, rule, [&](const Point &x, double w) {
          integral += w * evaluate(field, x);
          measure += w;
        });
        means[cell] = integral / measure;
      }
    return means;
  }

  SquaredNorms
  nodal_squared_norms(const FiniteElementMesh   &mesh,
                      const std::vector<double> &values,
                      const std::vector<bool>   &node_covered,
                      AnalyticField              field)
  {
    const int  dim  = mesh.dim;
    const auto rule = simplex_quadrature(dim);
    // Plain scalars: OpenMP reduces those, not struct members.
    double error = 0, exact_norm = 0, measure = 0;
#pragma omp parallel for schedule(static) reduction(+ : error, exact_norm, measure)
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        const CellType type  = mesh.cell_types[cell];
        const Index   *nodes = mesh.cell_nodes.data() + mesh.cell_offsets[cell];
        const int      n     = nodes_per_cell(type);
        if (!std::all_of(nodes, nodes + n, [&](Index k) {
              return node_covered[k];
            }))
          continue;
        // Integrate on the reference cell split into simplices, mapping each
        // quadrature point with the isoparametric map of the cell.
        const auto &reference = reference_nodes(type);
        for (const auto &sub_simplex : reference_simplices(type))
          {
            Point simplex[4];
            for (int v = 0; v <= dim; ++v)
              simplex[v] = reference[sub_simplex[v]];
            for_each_point_of_simplex(
              simplex, dim, rule, [&](const Point &xi, double weight) {
                double phi[8];
                Point  gradient[8];
                reference_shape(type, xi, phi, gradient);
                Point                x{0, 0, 0};
                std::array<Point, 3> jacobian{};
                double               discrete = 0;
                for (int k = 0; k < n; ++k)
                  {
                    const Point node = point_of(mesh.points, dim, nodes[k]);
                    for (int d = 0; d < dim; ++d)
                      {
                        x[d] += phi[k] * node[d];
                        for (int e = 0; e < dim; ++e)
                          jacobian[d][e] += node[d] * gradient[k][e];
                      }
                    discrete += phi[k] * values[nodes[k]];
                  }
                const double dx = weight * std::abs(determinant(jacobian, dim));
                const double exact = evaluate(field, x);
                error += dx * (exact - discrete) * (exact - discrete);
                exact_norm += dx * exact * exact;
                measure += dx;
              });
          }
      }
    return {error, exact_norm, measure};
  }

  SquaredNorms
  cellwise_squared_norms(const PolyhedralMesh      &mesh,
                         const std::vector<double> &values,
                         const std::vector<double> &cell_weights,
                         AnalyticField              field)
  {
    const auto rule  = simplex_quadrature(mesh.dim);
    double     error = 0, exact_norm = 0, measure = 0;
#pragma omp parallel for schedule(static) reduction(+ : error, exact_norm, measure)
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        if (cell_weights[cell] <= 0)
          continue;
        SquaredNorms cell_norms;
        for_each_point_of_cell(mesh, cell, rule, [&](const Point &x, double w) {
          const double exact = evaluate(field, x);
          cell_norms.error +=
            w * (exact - values[cell]) * (exact - values[cell]);
          cell_norms.exact += w * exact * exact;
          cell_norms.measure += w;
        });
        error += cell_weights[cell] * cell_norms.error;
        exact_norm += cell_weights[cell] * cell_norms.exact;
        measure += cell_weights[cell] * cell_norms.measure;
      }
    return {error, exact_norm, measure};
  }
} // namespace fsci::transfer::cli
