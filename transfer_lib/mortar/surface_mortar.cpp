// Assembly of the surface mortar operator: broad phase on a uniform grid of
// master bounding boxes, segment-based integration on the slave cells (2D:
// interval overlap on the slave line; 3D: convex clipping in the slave
// plane), dual basis per slave cell, and the merge into D, M, T and g~.
#include "transfer_lib/mortar/surface_mortar.hpp"

#include "transfer_lib/geometry/clipping.hpp"
#include "transfer_lib/mortar/gauss_legendre.hpp"
#include "transfer_lib/mortar/surface_geometry.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <omp.h>
#include <sstream>

namespace fsci::transfer
{
  namespace
  {
    using namespace surface_geometry;

    using ShapeValues = std::array<double, max_cell_nodes>;
    // A row-major matrix of at most max_cell_nodes x max_cell_nodes.
    using SmallMatrix = std::array<double, max_cell_nodes * max_cell_nodes>;

    double
    cross2(const Vector2 &a, const Vector2 &b)
    {
      return a[0] * b[1] - a[1] * b[0];
    }
    Vector2
    minus2(const Vector2 &a, const Vector2 &b)
    {
      return {a[0] - b[0], a[1] - b[1]};
    }

    // Nodal basis on the reference cell: segment [0, 1], triangle with
    // vertices (0,0), (1,0), (0,1), quadrilateral [0, 1]^2 in loop order.
    ShapeValues
    shape_values(const int    n_nodes,
                 const int    dim,
                 const double xi,
                 const double eta)
    {
      if (dim == 2)
        return {1.0 - xi, xi, 0.0, 0.0};
      if (n_nodes == 3)
        return {1.0 - xi - eta, xi, eta, 0.0};
      return {(1.0 - xi) * (1.0 - eta),
              xi * (1.0 - eta),
              xi * eta,
              (1.0 - xi) * eta};
    }

    // Derivatives of the bilinear basis: d/dxi and d/deta per node.
    void
    bilinear_gradients(const double                        xi,
                       const double                        eta,
                       std::array<double, max_cell_nodes> &d_xi,
                       std::array<double, max_cell_nodes> &d_eta)
    {
      d_xi  = {-(1.0 - eta), 1.0 - eta, eta, -eta};
      d_eta = {-(1.0 - xi), -xi, xi, 1.0 - xi};
    }

    // |dx/dxi x dx/deta| of a (possibly warped) quadrilateral.
    double
    quadrilateral_jacobian(const CellNodes &cell,
                           const double     xi,
                           const double     eta)
    {
      std::array<double, max_cell_nodes> d_xi, d_eta;
      bilinear_gradients(xi, eta, d_xi, d_eta);
      Vector3 tangent_xi{0.0, 0.0, 0.0}, tangent_eta{0.0, 0.0, 0.0};
      for (int a = 0; a < 4; ++a)
        {
          tangent_xi  = tangent_xi + d_xi[a] * cell.x[a];
          tangent_eta = tangent_eta + d_eta[a] * cell.x[a];
        }
      return norm(cross(tangent_xi, tangent_eta));
    }

    // Solves y(xi) = target for the bilinear map of a convex planar
    // quadrilateral by Newton's method; returns false if it does not
    // converge. Writes det(dy/dxi) at the solution.
    bool
    inverse_bilinear(const std::array<Vector2, 4> &corners,
                     const Vector2                &target,
                     double                       &xi,
                     double                       &eta,
                     double                       &determinant)
    {
      xi  = 0.5;
      eta = 0.5;
      for (int iteration = 0; iteration < 50; ++iteration)
        {
          std::array<double, max_cell_nodes> d_xi, d_eta;
          bilinear_gradients(xi, eta, d_xi, d_eta);
          const ShapeValues shape = shape_values(4, 3, xi, eta);
          Vector2           residual{-target[0], -target[1]};
          Vector2           column_xi{0.0, 0.0}, column_eta{0.0, 0.0};
          for (int a = 0; a < 4; ++a)
            for (int d = 0; d < 2; ++d)
              {
                residual[d] += shape[a] * corners[a][d];
                column_xi[d] += d_xi[a] * corners[a][d];
                column_eta[d] += d_eta[a] * corners[a][d];
              }
          determinant = cross2(column_xi, column_eta);
          if (determinant == 0.0)
            return false;
          const double step_xi  = cross2(residual, column_eta) / determinant;
          const double step_eta = cross2(column_xi, residual) / determinant;
          xi -= step_xi;
          eta -= step_eta;
          // Quadratic convergence: after a step below 1e-13 the error is
          // of the order of its square, far below round-off.
          if (std::abs(step_xi) + std::abs(step_eta) < 1e-13)
            {
              // The Jacobian at the converged point, not the last
              // iterate's.
              bilinear_gradients(xi, eta, d_xi, d_eta);
              column_xi  = {0.0, 0.0};
              column_eta = {0.0, 0.0};
              for (int a = 0; a < 4; ++a)
                for (int d = 0; d < 2; ++d)
                  {
                    column_xi[d] += d_xi[a] * corners[a][d];
                    column_eta[d] += d_eta[a] * corners[a][d];
                  }
              determinant = cross2(column_xi, column_eta);
              return true;
            }
        }
      return false;
    }

    // Inverse of a small symmetric positive definite matrix by Gauss-Jordan
    // elimination with partial pivoting (n <= 4).
    SmallMatrix
    invert(SmallMatrix matrix, const int n)
    {
      SmallMatrix inverse{};
      for (int i = 0; i < n; ++i)
        inverse[i * n + i] = 1.0;
      for (int column = 0; column < n; ++column)
        {
          int pivot = column;
          for (int row = column + 1; row < n; ++row)
            if (std::abs(matrix[row * n + column]) >
                std::abs(matrix[pivot * n + column]))
              pivot = row;
          for (int k = 0; k < n; ++k)
            {
              std::swap(matrix[column * n + k], matrix[pivot * n + k]);
              std::swap(inverse[column * n + k], inverse[pivot * n + k]);
            }
          const double diagonal = matrix[column * n + column];
          for (int k = 0; k < n; ++k)
            {
              matrix[column * n + k] /= diagonal;
              inverse[column * n + k] /= diagonal;
            }
          for (int row = 0; row < n; ++row)
            if (row != column)
              {
                const double factor = matrix[row * n + column];
                for (int k = 0; k < n; ++k)
                  {
                    matrix[row * n + k] -= factor * matrix[column * n + k];
                    inverse[row * n + k] -= factor * inverse[column * n + k];
                  }
              }
        }
      return inverse;
    }

    // Accumulates ∫ phi_k and ∫ phi_k phi_l from weighted shape values.
    struct CellMass
    {
      int                                n_nodes = 0;
      std::array<double, max_cell_nodes> lumped{};
      SmallMatrix                        consistent{};
      double                             measure = 0.0;

      void
      add(const double weight, const ShapeValues &shape)
      {
        measure += weight;
        for (int k = 0; k < n_nodes; ++k)
          {
            lumped[k] += weight * shape[k];
            for (int l = 0; l < n_nodes; ++l)
              consistent[k * n_nodes + l] += weight * shape[k] * shape[l];
          }
      }

      // A = D M^{-1}, row-major.
      SmallMatrix
      dual_coefficients() const
      {
        SmallMatrix coefficients = invert(consistent, n_nodes);
        for (int k = 0; k < n_nodes; ++k)
          for (int l = 0; l < n_nodes; ++l)
            coefficients[k * n_nodes + l] *= lumped[k];
        return coefficients;
      }
    };

    // ∫_K phi_k and ∫_K phi_k phi_l over a whole slave cell.
    CellMass
    whole_cell_mass(const CellNodes &cell,
                    const int        dim,
                    const int        quadrature_degree)
    {
      CellMass mass;
      mass.n_nodes = cell.count;
      if (dim == 2)
        {
          const double         length = norm(cell.x[1] - cell.x[0]);
          const LineQuadrature rule   = gauss_legendre_for_degree(2);
          for (std::size_t q = 0; q < rule.points.size(); ++q)
            mass.add(rule.weights[q] * length,
                     shape_values(2, 2, rule.points[q], 0.0));
        }
      else if (cell.count == 3)
        {
          const double                      area = norm(area_vector(cell, dim));
          const geometry::SimplexQuadrature rule =
            geometry::triangle_quadrature(std::max(2, quadrature_degree));
          for (int q = 0; q < rule.n_points; ++q)
            mass.add(rule.weights[q] * area,
                     shape_values(3,
                                  3,
                                  rule.barycentric[3 * q + 1],
                                  rule.barycentric[3 * q + 2]));
        }
      else
        {
          const LineQuadrature rule =
            gauss_legendre_for_degree(std::max(2, quadrature_degree) + 2);
          for (std::size_t i = 0; i < rule.points.size(); ++i)
            for (std::size_t j = 0; j < rule.points.size(); ++j)
              {
                const double xi = rule.points[i], eta = rule.points[j];
                mass.add(rule.weights[i] * rule.weights[j] *
                           quadrilateral_jacobian(cell, xi, eta),
                         shape_values(4, 3, xi, eta));
              }
        }
      return mass;
    }

    // A slave cell seen from its plane: origin, unit normal, tangents, and
    // the cell's nodes in plane coordinates (3D).
    struct SlaveFrame
    {
      Vector3                origin{};
      Vector3                normal{};
      Vector3                tangent_1{};
      Vector3                tangent_2{};
      std::array<Vector2, 4> plane_nodes{};
      double                 length = 0.0; // 2D: segment length

      Vector2
      to_plane(const Vector3 &x) const
      {
        const Vector3 relative = x - origin;
        return {dot(relative, tangent_1), dot(relative, tangent_2)};
      }
    };

    SlaveFrame
    slave_frame(const CellNodes &cell, const int dim)
    {
      SlaveFrame    frame;
      const Vector3 area = area_vector(cell, dim);
      frame.normal       = (1.0 / norm(area)) * area;
      if (dim == 2)
        {
          frame.origin    = cell.x[0];
          frame.length    = norm(cell.x[1] - cell.x[0]);
          frame.tangent_1 = (1.0 / frame.length) * (cell.x[1] - cell.x[0]);
          return frame;
        }
      frame.origin = {0.0, 0.0, 0.0};
      for (int a = 0; a < cell.count; ++a)
        frame.origin = frame.origin + (1.0 / cell.count) * cell.x[a];
      Vector3 edge    = cell.x[1] - cell.x[0];
      edge            = edge - dot(edge, frame.normal) * frame.normal;
      frame.tangent_1 = (1.0 / norm(edge)) * edge;
      frame.tangent_2 = cross(frame.normal, frame.tangent_1);
      for (int a = 0; a < cell.count; ++a)
        frame.plane_nodes[a] = frame.to_plane(cell.x[a]);
      return frame;
    }

    // Reference coordinates of a plane point in a triangle with the given
    // projected vertices.
    bool
    triangle_coordinates(const std::array<Vector2, 4> &vertices,
                         const Vector2                &point,
                         double                       &xi,
                         double                       &eta)
    {
      const Vector2 e1          = minus2(vertices[1], vertices[0]);
      const Vector2 e2          = minus2(vertices[2], vertices[0]);
      const Vector2 r           = minus2(point, vertices[0]);
      const double  determinant = cross2(e1, e2);
      if (determinant == 0.0)
        return false;
      xi  = cross2(r, e2) / determinant;
      eta = cross2(e1, r) / determinant;
      return true;
    }

    // One quadrature point of the overlap of a slave cell with a master
    // cell.
    struct OverlapPoint
    {
      double      weight; // area element on the slave surface
      ShapeValues slave_shape;
      Index       master_cell;
      ShapeValues master_shape;
      double      gap;
    };

    struct Triplet
    {
      Index  row;
      Index  column;
      double value;
    };

    // Everything one thread accumulates.
    struct ThreadResult
    {
      std::vector<double>  dual_diagonal;
      std::vector<double>  support_measure;
      std::vector<double>  covered_measure;
      std::vector<double>  weighted_gap;
      std::vector<Triplet> mortar_entries;
      double               overlap_area    = 0.0;
      double               slave_area      = 0.0;
      std::int64_t         candidates      = 0;
      std::int64_t         pairs           = 0;
      std::int64_t         skipped_masters = 0;
      std::int64_t         failed_points   = 0;
    };

    struct Box
    {
      std::array<double, 3> lower{};
      std::array<double, 3> upper{};
    };

    Box
    bounding_box(const CellNodes &cell)
    {
      Box box;
      for (int d = 0; d < 3; ++d)
        {
          box.lower[d] = box.upper[d] = cell.x[0][d];
          for (int a = 1; a < cell.count; ++a)
            {
              box.lower[d] = std::min(box.lower[d], cell.x[a][d]);
              box.upper[d] = std::max(box.upper[d], cell.x[a][d]);
            }
        }
      return box;
    }

    // The bounding box of the slave cell swept along its normal by
    // ±distance: every master point that projects onto the cell at a normal
    // distance up to `distance` lies inside. A margin of round-off size keeps
    // masters that touch the slave cell's plane.
    Box
    swept_box(const CellNodes &cell,
              const Vector3   &normal,
              const int        dim,
              const double     distance)
    {
      Box    box      = bounding_box(cell);
      double diameter = 0.0;
      for (int d = 0; d < dim; ++d)
        diameter = std::max(diameter, box.upper[d] - box.lower[d]);
      for (int d = 0; d < dim; ++d)
        {
          const double reach =
            distance * std::abs(normal[d]) + 1e-10 * diameter;
          box.lower[d] -= reach;
          box.upper[d] += reach;
        }
      return box;
    }

    bool
    boxes_overlap(const Box &a, const Box &b)
    {
      for (int d = 0; d < 3; ++d)
        if (a.upper[d] < b.lower[d] || b.upper[d] < a.lower[d])
          return false;
      return true;
    }

    // Master cells bucketed in a uniform grid over their bounding boxes:
    // about one grid cell per master cell size, so a query visits O(1)
    // buckets.
    class MasterGrid
    {
    public:
      MasterGrid(const std::vector<Box> &master_boxes, const int dim)
          : boxes(master_boxes)
      {
        Box    all         = boxes.front();
        double mean_extent = 0.0;
        for (const Box &box : boxes)
          {
            double extent = 0.0;
            for (int d = 0; d < dim; ++d)
              {
                all.lower[d] = std::min(all.lower[d], box.lower[d]);
                all.upper[d] = std::max(all.upper[d], box.upper[d]);
                extent       = std::max(extent, box.upper[d] - box.lower[d]);
              }
            mean_extent += extent / boxes.size();
          }
        domain = all;
        // Cap the number of buckets at a few per master cell.
        const double max_buckets = 4.0 * boxes.size() + 8.0;
        double       bucket_size = std::max(mean_extent, 1e-300);
        for (;;)
          {
            double total = 1.0;
            for (int d = 0; d < 3; ++d)
              {
                const double extent =
                  d < dim ? all.upper[d] - all.lower[d] : 0.0;
                n_buckets[d] =
                  d < dim ? std::max(1,
                                     static_cast<int>(
                                       std::min(extent / bucket_size, 1e6))) :
                            1;
                total *= n_buckets[d];
              }
            if (total <= max_buckets)
              break;
            bucket_size *= 1.5;
          }
        // A flat surface has zero extent across itself: one bucket there.
        for (int d = 0; d < 3; ++d)
          {
            const double extent = d < dim ? all.upper[d] - all.lower[d] : 0.0;
            spacing[d]          = extent > 0.0 ? extent / n_buckets[d] : 1.0;
          }

        const std::size_t total_buckets =
          static_cast<std::size_t>(n_buckets[0]) * n_buckets[1] * n_buckets[2];
        bucket_offsets.assign(total_buckets + 1, 0);
        for (int pass = 0; pass < 2; ++pass)
          {
            std::vector<std::size_t> fill;
            if (pass == 1)
              {
                for (std::size_t b = 0; b < total_buckets; ++b)
                  bucket_offsets[b + 1] += bucket_offsets[b];
                bucket_cells.resize(bucket_offsets.back());
                fill.assign(bucket_offsets.begin(), bucket_offsets.end() - 1);
              }
            for (Index cell = 0; cell < static_cast<Index>(boxes.size());
                 ++cell)
              for_each_bucket(boxes[cell],
                              [&](const std::size_t bucket)
                                {
                                  if (pass == 0)
                                    ++bucket_offsets[bucket + 1];
                                  else
                                    bucket_cells[fill[bucket]++] = cell;
                                });
          }
      }

      // Calls callback(master cell) once for every master whose box
      // overlaps `query`; `stamp` (one entry per master cell, owned by the
      // calling thread) removes the duplicates of cells in several buckets.
      template <typename Callback>
      void
      for_each_overlapping(const Box          &query,
                           std::vector<Index> &stamp,
                           const Index         stamp_value,
                           Callback          &&callback) const
      {
        if (!boxes_overlap(query, domain))
          return;
        for_each_bucket(query,
                        [&](const std::size_t bucket)
                          {
                            for (std::size_t i = bucket_offsets[bucket];
                                 i < bucket_offsets[bucket + 1];
                                 ++i)
                              {
                                const Index cell = bucket_cells[i];
                                if (stamp[cell] == stamp_value)
                                  continue;
                                stamp[cell] = stamp_value;
                                if (boxes_overlap(query, boxes[cell]))
                                  callback(cell);
                              }
                          });
      }

    private:
      template <typename Callback>
      void
      for_each_bucket(const Box &box, Callback &&callback) const
      {
        std::array<int, 3> first{}, last{};
        for (int d = 0; d < 3; ++d)
          {
            auto clamp_index = [&](const double x)
              {
                const double position = (x - domain.lower[d]) / spacing[d];
                return std::clamp(static_cast<int>(std::floor(position)),
                                  0,
                                  n_buckets[d] - 1);
              };
            first[d] = clamp_index(box.lower[d]);
            last[d]  = clamp_index(box.upper[d]);
          }
        for (int k = first[2]; k <= last[2]; ++k)
          for (int j = first[1]; j <= last[1]; ++j)
            for (int i = first[0]; i <= last[0]; ++i)
              callback((static_cast<std::size_t>(k) * n_buckets[1] + j) *
                         n_buckets[0] +
                       i);
      }

      const std::vector<Box>  &boxes;
      Box                      domain;
      std::array<int, 3>       n_buckets{1, 1, 1};
      std::array<double, 3>    spacing{1.0, 1.0, 1.0};
      std::vector<std::size_t> bucket_offsets;
      std::vector<Index>       bucket_cells;
    };

    // The overlap of a 2D slave segment with a master segment: interval
    // overlap of the master's projection on the slave line, Gauss points on
    // it.
    bool
    integrate_segment_pair(const CellNodes           &slave,
                           const SlaveFrame          &frame,
                           const CellNodes           &master,
                           const Index                master_cell,
                           const LineQuadrature      &rule,
                           std::vector<OverlapPoint> &points)
    {
      const double s0 =
        dot(master.x[0] - slave.x[0], frame.tangent_1) / frame.length;
      const double s1 =
        dot(master.x[1] - slave.x[0], frame.tangent_1) / frame.length;
      if (std::abs(s1 - s0) <= 1e-14)
        return false;
      const double lower = std::max(0.0, std::min(s0, s1));
      const double upper = std::min(1.0, std::max(s0, s1));
      // A shared end point or a touching end is no overlap.
      if (upper - lower <= 1e-14)
        return false;
      for (std::size_t q = 0; q < rule.points.size(); ++q)
        {
          const double  xi       = lower + (upper - lower) * rule.points[q];
          const double  eta      = (xi - s0) / (s1 - s0);
          const Vector3 on_slave = slave.x[0] + xi * (slave.x[1] - slave.x[0]);
          const Vector3 on_master =
            master.x[0] + eta * (master.x[1] - master.x[0]);
          points.push_back({rule.weights[q] * (upper - lower) * frame.length,
                            shape_values(2, 2, xi, 0.0),
                            master_cell,
                            shape_values(2, 2, eta, 0.0),
                            dot(frame.normal, on_master - on_slave)});
        }
      return true;
    }

    // The convex pieces of a counter-clockwise loop of 3 or 4 vertices: the
    // loop itself when it is convex, otherwise (a projected master
    // quadrilateral may be non-convex) two triangles along the diagonal that
    // lies inside it. Returns the number of pieces (0 if the loop is folded).
    int
    convex_pieces(const std::array<Vector2, 4>          &loop,
                  const int                              n_vertices,
                  std::array<std::array<Vector2, 4>, 2> &pieces,
                  std::array<int, 2>                    &piece_sizes)
    {
      bool convex = true;
      for (int i = 0; i < n_vertices; ++i)
        convex = convex &&
                 geometry::signed_area(loop[(i + n_vertices - 1) % n_vertices],
                                       loop[i],
                                       loop[(i + 1) % n_vertices]) > 0.0;
      if (convex)
        {
          pieces[0]      = loop;
          piece_sizes[0] = n_vertices;
          return 1;
        }
      if (n_vertices == 3)
        return 0;
      for (int start = 0; start < 2; ++start)
        {
          const Vector2 &a = loop[start], &b = loop[start + 1],
                        &c = loop[(start + 2) % 4], &d = loop[(start + 3) % 4];
          if (geometry::signed_area(a, b, c) > 0.0 &&
              geometry::signed_area(a, c, d) > 0.0)
            {
              pieces[0]   = {a, b, c, c};
              pieces[1]   = {a, c, d, d};
              piece_sizes = {3, 3};
              return 2;
            }
        }
      return 0;
    }

    // The overlap of a 3D slave cell with a master cell: the master is
    // projected onto the slave plane along the slave normal, both are split
    // into triangles, each pair is clipped, and a triangle rule on a fan of
    // each clipped polygon gives the quadrature points.
    bool
    integrate_face_pair(const CellNodes                   &slave,
                        const SlaveFrame                  &frame,
                        const CellNodes                   &master,
                        const Index                        master_cell,
                        const geometry::SimplexQuadrature &rule,
                        std::vector<OverlapPoint>         &points,
                        std::int64_t                      &skipped_masters,
                        std::int64_t                      &failed_points)
    {
      std::array<Vector2, 4> master_plane{};
      for (int b = 0; b < master.count; ++b)
        master_plane[b] = frame.to_plane(master.x[b]);
      // The master faces the slave, so its projection runs clockwise in the
      // slave frame: reverse it for the counter-clockwise clipping routines.
      std::array<Vector2, 4> master_loop{};
      for (int b = 0; b < master.count; ++b)
        master_loop[b] = master_plane[master.count - 1 - b];

      // The slave cell is convex in its plane (validated); the master's
      // projection is clipped against it piece by piece.
      std::array<std::array<Vector2, 4>, 2> master_pieces;
      std::array<int, 2>                    piece_sizes{};
      const int                             n_master_pieces =
        convex_pieces(master_loop, master.count, master_pieces, piece_sizes);
      if (n_master_pieces == 0)
        {
          ++skipped_masters;
          return false;
        }

      double slave_plane_area = 0.0;
      for (int a = 0; a < slave.count; ++a)
        slave_plane_area +=
          0.5 * cross2(frame.plane_nodes[a],
                       frame.plane_nodes[(a + 1) % slave.count]);

      bool overlapping = false;
      for (int piece = 0; piece < n_master_pieces; ++piece)
        {
          geometry::ClippedPolygon polygon;
          polygon.set_polygon(frame.plane_nodes.data(), slave.count);
          std::array<geometry::HalfSpace2, 4> half_spaces;
          const int                           n_half_spaces =
            geometry::half_spaces_of_polygon(master_pieces[piece].data(),
                                             piece_sizes[piece],
                                             half_spaces.data());
          bool inside = true;
          for (int h = 0; h < n_half_spaces && inside; ++h)
            inside = polygon.clip(half_spaces[h]);
          if (!inside || polygon.empty() ||
              polygon.moments(0).measure <= 1e-14 * slave_plane_area)
            continue;
          overlapping = true;
          polygon.for_each_triangle(
            [&](const Vector2 &a, const Vector2 &b, const Vector2 &c)
              {
                const double area = geometry::signed_area(a, b, c);
                if (area <= 0.0)
                  return;
                for (int q = 0; q < rule.n_points; ++q)
                  {
                    const double *lambda = rule.barycentric + 3 * q;
                    const Vector2 y{lambda[0] * a[0] + lambda[1] * b[0] +
                                      lambda[2] * c[0],
                                    lambda[0] * a[1] + lambda[1] * b[1] +
                                      lambda[2] * c[1]};
                    // Slave point with this projection, and the ratio of the
                    // surface area element to the plane's (1 unless warped).
                    double xi, eta, area_ratio = 1.0;
                    if (slave.count == 3)
                      triangle_coordinates(frame.plane_nodes, y, xi, eta);
                    else
                      {
                        double plane_jacobian;
                        if (!inverse_bilinear(
                              frame.plane_nodes, y, xi, eta, plane_jacobian))
                          {
                            ++failed_points;
                            continue;
                          }
                        area_ratio = quadrilateral_jacobian(slave, xi, eta) /
                                     plane_jacobian;
                      }
                    const ShapeValues slave_shape =
                      shape_values(slave.count, 3, xi, eta);
                    Vector3 on_slave{0.0, 0.0, 0.0};
                    for (int k = 0; k < slave.count; ++k)
                      on_slave = on_slave + slave_shape[k] * slave.x[k];

                    double     master_xi, master_eta, unused_determinant;
                    const bool found = master.count == 3 ?
                                         triangle_coordinates(master_plane,
                                                              y,
                                                              master_xi,
                                                              master_eta) :
                                         inverse_bilinear(master_plane,
                                                          y,
                                                          master_xi,
                                                          master_eta,
                                                          unused_determinant);
                    if (!found)
                      {
                        ++failed_points;
                        continue;
                      }
                    const ShapeValues master_shape =
                      shape_values(master.count, 3, master_xi, master_eta);
                    Vector3 on_master{0.0, 0.0, 0.0};
                    for (int j = 0; j < master.count; ++j)
                      on_master = on_master + master_shape[j] * master.x[j];

                    points.push_back({rule.weights[q] * area * area_ratio,
                                      slave_shape,
                                      master_cell,
                                      master_shape,
                                      dot(frame.normal, on_master - on_slave)});
                  }
              });
        }
      return overlapping;
    }

    double
    largest_cell_diameter(const SurfaceMesh &surface)
    {
      double diameter = 0.0;
      for (Index cell = 0; cell < surface.n_cells(); ++cell)
        {
          const CellNodes nodes = cell_nodes(surface, cell);
          for (int a = 0; a < nodes.count; ++a)
            for (int b = a + 1; b < nodes.count; ++b)
              diameter = std::max(diameter, norm(nodes.x[a] - nodes.x[b]));
        }
      return diameter;
    }

    // The CSR matrix of the threads' entries, kept rows only. A counting
    // sort by row keeps the entries in thread order, i.e. in slave cell
    // order, and a stable sort by column within each row sums the duplicates
    // in that order: the result does not depend on the timing of the
    // threads.
    SparseMatrix
    to_csr(const std::vector<ThreadResult> &parts,
           const std::vector<char>         &keep_row,
           const Index                      n_rows,
           const Index                      n_columns,
           const int                        threads)
    {
      std::vector<std::int64_t> row_start(static_cast<std::size_t>(n_rows) + 1,
                                          0);
      for (const ThreadResult &part : parts)
        for (const Triplet &entry : part.mortar_entries)
          if (keep_row[entry.row])
            ++row_start[entry.row + 1];
      for (Index row = 0; row < n_rows; ++row)
        row_start[row + 1] += row_start[row];

      std::vector<std::pair<Index, double>> by_row(row_start.back());
      std::vector<std::int64_t> fill(row_start.begin(), row_start.end() - 1);
      for (const ThreadResult &part : parts)
        for (const Triplet &entry : part.mortar_entries)
          if (keep_row[entry.row])
            by_row[fill[entry.row]++] = {entry.column, entry.value};

      std::vector<std::int64_t> n_unique(n_rows, 0);
#pragma omp parallel for num_threads(threads) schedule(static)
      for (Index row = 0; row < n_rows; ++row)
        {
          const auto first = by_row.begin() + row_start[row];
          const auto last  = by_row.begin() + row_start[row + 1];
          std::stable_sort(first,
                           last,
                           [](const auto &a, const auto &b)
                             { return a.first < b.first; });
          // Sum runs of equal columns into their first entry.
          auto unique_end = first;
          for (auto entry = first; entry != last; ++entry)
            if (unique_end != first && (unique_end - 1)->first == entry->first)
              (unique_end - 1)->second += entry->second;
            else
              *unique_end++ = *entry;
          n_unique[row] = unique_end - first;
        }

      SparseMatrix matrix;
      matrix.n_rows = n_rows;
      matrix.n_cols = n_columns;
      matrix.row_offsets.assign(static_cast<std::size_t>(n_rows) + 1, 0);
      for (Index row = 0; row < n_rows; ++row)
        matrix.row_offsets[row + 1] = matrix.row_offsets[row] + n_unique[row];
      matrix.columns.resize(matrix.row_offsets.back());
      matrix.values.resize(matrix.row_offsets.back());
#pragma omp parallel for num_threads(threads) schedule(static)
      for (Index row = 0; row < n_rows; ++row)
        for (std::int64_t i = 0; i < n_unique[row]; ++i)
          {
            matrix.columns[matrix.row_offsets[row] + i] =
              by_row[row_start[row] + i].first;
            matrix.values[matrix.row_offsets[row] + i] =
              by_row[row_start[row] + i].second;
          }
      return matrix;
    }
  } // namespace

  std::vector<double>
  dual_basis_coefficients(const SurfaceMesh &surface,
                          const Index        cell,
                          const int          quadrature_degree)
  {
    if (cell < 0 || cell >= surface.n_cells())
      throw InputError("surface '" + surface.name + "': cell " +
                       std::to_string(cell) + " out of range [0, " +
                       std::to_string(surface.n_cells()) + ")");
    const CellNodes   nodes = cell_nodes(surface, cell);
    const SmallMatrix coefficients =
      whole_cell_mass(nodes, surface.dim, quadrature_degree)
        .dual_coefficients();
    return std::vector<double>(coefficients.begin(),
                               coefficients.begin() +
                                 nodes.count * nodes.count);
  }

  MortarOperator
  assemble_mortar_operator(const SurfaceMesh   &slave,
                           const SurfaceMesh   &master,
                           const MortarOptions &options)
  {
    const auto start = std::chrono::steady_clock::now();
    validate(slave);
    validate(master);
    if (slave.dim != master.dim)
      throw InputError("dimension mismatch: slave surface '" + slave.name +
                       "' is " + std::to_string(slave.dim) +
                       "D, master surface '" + master.name + "' is " +
                       std::to_string(master.dim) + "D");
    if (options.quadrature_degree < 1 || options.quadrature_degree > 8)
      throw InputError("mortar options: quadrature_degree " +
                       std::to_string(options.quadrature_degree) +
                       " is not in [1, 8]");
    if (options.threads < 1)
      throw InputError("mortar options: threads must be at least 1");

    const int    dim = slave.dim;
    const double search_distance =
      options.search_distance >= 0.0 ?
        options.search_distance :
        2.0 *
          std::max(largest_cell_diameter(slave), largest_cell_diameter(master));

    MortarOperator result;
    result.dim            = dim;
    result.n_slave_nodes  = slave.n_nodes();
    result.n_master_nodes = master.n_nodes();
    result.normals        = nodal_normals(slave);

    std::vector<Box> master_boxes(master.n_cells());
    for (Index cell = 0; cell < master.n_cells(); ++cell)
      master_boxes[cell] = bounding_box(cell_nodes(master, cell));
    const MasterGrid grid(master_boxes, dim);

    const LineQuadrature line_rule =
      gauss_legendre_for_degree(options.quadrature_degree);
    const geometry::SimplexQuadrature triangle_rule =
      dim == 3 ? geometry::triangle_quadrature(options.quadrature_degree) :
                 geometry::SimplexQuadrature{};

    const std::size_t         n_slave_nodes = slave.n_nodes();
    std::vector<ThreadResult> thread_results(options.threads);

#pragma omp parallel num_threads(options.threads)
    {
      ThreadResult &mine = thread_results[omp_get_thread_num()];
      mine.dual_diagonal.assign(n_slave_nodes, 0.0);
      mine.support_measure.assign(n_slave_nodes, 0.0);
      mine.covered_measure.assign(n_slave_nodes, 0.0);
      mine.weighted_gap.assign(n_slave_nodes, 0.0);
      std::vector<Index>        stamp(master.n_cells(), -1);
      std::vector<OverlapPoint> points;

      // Static schedule: each thread takes a contiguous block of slave
      // cells, so concatenating the threads' entries keeps the cell order
      // and the sums do not depend on timing.
#pragma omp for schedule(static)
      for (Index cell = 0; cell < slave.n_cells(); ++cell)
        {
          const CellNodes  nodes    = cell_nodes(slave, cell);
          const SlaveFrame frame    = slave_frame(nodes, dim);
          const Index     *node_ids = slave.nodes_of(cell);
          const CellMass   whole =
            whole_cell_mass(nodes, dim, options.quadrature_degree);
          mine.slave_area += whole.measure;
          for (int k = 0; k < nodes.count; ++k)
            mine.support_measure[node_ids[k]] += whole.lumped[k];

          points.clear();
          const Box query =
            swept_box(nodes, frame.normal, dim, search_distance);
          grid.for_each_overlapping(
            query,
            stamp,
            cell,
            [&](const Index master_cell)
              {
                ++mine.candidates;
                const CellNodes master_nodes = cell_nodes(master, master_cell);
                const Vector3   master_area  = area_vector(master_nodes, dim);
                // Only a master cell that faces the slave cell is a contact
                // partner (this also drops cells seen edge-on).
                if (dot(master_area, frame.normal) >=
                    -1e-12 * norm(master_area))
                  return;
                const bool overlapping =
                  dim == 2 ? integrate_segment_pair(nodes,
                                                    frame,
                                                    master_nodes,
                                                    master_cell,
                                                    line_rule,
                                                    points) :
                             integrate_face_pair(nodes,
                                                 frame,
                                                 master_nodes,
                                                 master_cell,
                                                 triangle_rule,
                                                 points,
                                                 mine.skipped_masters,
                                                 mine.failed_points);
                if (overlapping)
                  ++mine.pairs;
              });
          if (points.empty())
            {
              if (options.dual_basis_domain == DualBasisDomain::whole_cell)
                for (int k = 0; k < nodes.count; ++k)
                  mine.dual_diagonal[node_ids[k]] += whole.lumped[k];
              continue;
            }

          CellMass covered;
          covered.n_nodes = nodes.count;
          for (const OverlapPoint &point : points)
            covered.add(point.weight, point.slave_shape);
          mine.overlap_area += covered.measure;
          for (int k = 0; k < nodes.count; ++k)
            mine.covered_measure[node_ids[k]] += covered.lumped[k];

          const bool on_covered_part =
            options.dual_basis_domain == DualBasisDomain::covered_part;
          // A sliver overlap would make the covered mass matrix singular;
          // such a cell contributes nothing in covered_part mode.
          if (on_covered_part &&
              covered.measure <= options.coverage_threshold * whole.measure)
            continue;
          const CellMass   &biorthogonal_on = on_covered_part ? covered : whole;
          const SmallMatrix dual = biorthogonal_on.dual_coefficients();
          for (int k = 0; k < nodes.count; ++k)
            mine.dual_diagonal[node_ids[k]] += biorthogonal_on.lumped[k];

          // The points come grouped by master cell: one local matrix each.
          for (std::size_t first = 0; first < points.size();)
            {
              const Index master_cell = points[first].master_cell;
              const int   n_master    = master.n_cell_nodes(master_cell);
              SmallMatrix local{};
              std::array<double, max_cell_nodes> local_gap{};
              std::size_t                        last = first;
              for (; last < points.size() &&
                     points[last].master_cell == master_cell;
                   ++last)
                {
                  const OverlapPoint &point = points[last];
                  for (int k = 0; k < nodes.count; ++k)
                    {
                      double psi = 0.0;
                      for (int l = 0; l < nodes.count; ++l)
                        psi += dual[k * nodes.count + l] * point.slave_shape[l];
                      const double weighted_psi = point.weight * psi;
                      local_gap[k] += weighted_psi * point.gap;
                      for (int j = 0; j < n_master; ++j)
                        local[k * max_cell_nodes + j] +=
                          weighted_psi * point.master_shape[j];
                    }
                }
              const Index *master_ids = master.nodes_of(master_cell);
              for (int k = 0; k < nodes.count; ++k)
                {
                  mine.weighted_gap[node_ids[k]] += local_gap[k];
                  for (int j = 0; j < n_master; ++j)
                    mine.mortar_entries.push_back(
                      {node_ids[k],
                       master_ids[j],
                       local[k * max_cell_nodes + j]});
                }
              first = last;
            }
        }
    }

    // Merge in thread order.
    result.dual_diagonal.assign(n_slave_nodes, 0.0);
    result.weighted_gap.assign(n_slave_nodes, 0.0);
    result.covered_fraction.assign(n_slave_nodes, 0.0);
    std::vector<double> support_measure(n_slave_nodes, 0.0);
    std::vector<double> covered_measure(n_slave_nodes, 0.0);
    std::int64_t        skipped_masters = 0, failed_points = 0;
    for (ThreadResult &part : thread_results)
      {
        // OpenMP may run fewer threads than asked for.
        if (part.dual_diagonal.empty())
          continue;
        for (std::size_t k = 0; k < n_slave_nodes; ++k)
          {
            result.dual_diagonal[k] += part.dual_diagonal[k];
            result.weighted_gap[k] += part.weighted_gap[k];
            support_measure[k] += part.support_measure[k];
            covered_measure[k] += part.covered_measure[k];
          }
        result.overlap_area += part.overlap_area;
        result.slave_area += part.slave_area;
        result.statistics.candidates += part.candidates;
        result.statistics.pairs += part.pairs;
        skipped_masters += part.skipped_masters;
        failed_points += part.failed_points;
      }

    std::vector<char> is_candidate(n_slave_nodes, 0);
    for (std::size_t k = 0; k < n_slave_nodes; ++k)
      {
        if (support_measure[k] > 0.0)
          result.covered_fraction[k] =
            std::min(1.0, covered_measure[k] / support_measure[k]);
        if (result.covered_fraction[k] > options.coverage_threshold &&
            result.dual_diagonal[k] > 0.0)
          {
            is_candidate[k] = 1;
            result.candidate_nodes.push_back(static_cast<Index>(k));
          }
        else
          result.weighted_gap[k] = 0.0;
      }
    result.mortar_matrix   = to_csr(thread_results,
                                    is_candidate,
                                    result.n_slave_nodes,
                                    result.n_master_nodes,
                                    options.threads);
    result.transfer_matrix = result.mortar_matrix;
    for (Index row = 0; row < result.n_slave_nodes; ++row)
      for (std::int64_t i = result.transfer_matrix.row_offsets[row];
           i < result.transfer_matrix.row_offsets[row + 1];
           ++i)
        result.transfer_matrix.values[i] /= result.dual_diagonal[row];

    if (result.candidate_nodes.empty())
      {
        std::ostringstream message;
        message << "no overlap: no cell of the master surface '" << master.name
                << "' faces a cell of the slave surface '" << slave.name
                << "' within the search distance " << search_distance
                << "; the mortar operator is empty";
        result.warnings.push_back(message.str());
      }
    if (skipped_masters > 0)
      result.warnings.push_back(
        std::to_string(skipped_masters) +
        " master quadrilaterals were skipped: their projection onto a slave "
        "plane folds over");
    if (failed_points > 0)
      result.warnings.push_back(
        std::to_string(failed_points) +
        " quadrature points were dropped: the inverse bilinear map did not "
        "converge");

    result.statistics.threads = options.threads;
    result.statistics.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    return result;
  }
} // namespace fsci::transfer
