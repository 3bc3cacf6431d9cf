// Shapes for the geometry tests: rotated boxes in gmsh node order, random
// tetrahedra, and cells given the OpenFOAM way (faces over shared points).
#pragma once

#include "transfer_lib/geometry/clipping.hpp"

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace fsci::transfer::geometry::test_support
{
  using Matrix3 = std::array<Vector3, 3>; // rows

  inline Vector3
  apply(const Matrix3 &rotation, const Vector3 &x)
  {
    Vector3 y{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        y[i] += rotation[i][j] * x[j];
    return y;
  }

  // A uniformly random proper rotation, from a random unit quaternion.
  inline Matrix3
  random_rotation(std::mt19937_64 &random)
  {
    std::normal_distribution<double> normal;
    double                           q[4], norm = 0.0;
    for (double &component : q)
      {
        component = normal(random);
        norm += component * component;
      }
    norm           = std::sqrt(norm);
    const double w = q[0] / norm, x = q[1] / norm, y = q[2] / norm,
                 z = q[3] / norm;
    return {
      {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
       {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
       {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  }

  inline Matrix3
  identity()
  {
    return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  }

  // Corners of the box centre + rotation * [-h, h], gmsh/VTK hexahedron order.
  inline std::array<Vector3, 8>
  box_corners(const Vector3 &centre,
              const Vector3 &half_sizes,
              const Matrix3 &rotation)
  {
    static constexpr int   signs[8][3] = {{-1, -1, -1},
                                          {1, -1, -1},
                                          {1, 1, -1},
                                          {-1, 1, -1},
                                          {-1, -1, 1},
                                          {1, -1, 1},
                                          {1, 1, 1},
                                          {-1, 1, 1}};
    std::array<Vector3, 8> corners;
    for (int i = 0; i < 8; ++i)
      {
        const Vector3 local{signs[i][0] * half_sizes[0],
                            signs[i][1] * half_sizes[1],
                            signs[i][2] * half_sizes[2]};
        const Vector3 turned = apply(rotation, local);
        for (int d = 0; d < 3; ++d)
          corners[i][d] = centre[d] + turned[d];
      }
    return corners;
  }

  // A convex cell the OpenFOAM way, for half_spaces_of_polyhedron.
  struct FaceCell
  {
    std::vector<double> points; // 3 per point
    std::vector<Index>  face_offsets{0};
    std::vector<Index>  face_vertices;
    std::vector<Index>  cell_faces;

    void
    add_face(const std::vector<Index> &loop)
    {
      cell_faces.push_back(static_cast<Index>(face_offsets.size() - 1));
      face_vertices.insert(face_vertices.end(), loop.begin(), loop.end());
      face_offsets.push_back(static_cast<Index>(face_vertices.size()));
    }

    std::vector<HalfSpace3>
    half_spaces() const
    {
      std::vector<HalfSpace3> planes(cell_faces.size());
      const int               n =
        half_spaces_of_polyhedron(points.data(),
                                  face_offsets.data(),
                                  face_vertices.data(),
                                  cell_faces.data(),
                                  static_cast<int>(cell_faces.size()),
                                  planes.data());
      planes.resize(n);
      return planes;
    }
  };

  // The six faces of a hexahedron in gmsh order, each loop reversed or not
  // at random (OpenFOAM faces are oriented from owner to neighbour).
  inline FaceCell
  hexahedron_cell(const std::array<Vector3, 8> &corners,
                  std::mt19937_64              *random = nullptr)
  {
    FaceCell cell;
    for (const Vector3 &x : corners)
      cell.points.insert(cell.points.end(), x.begin(), x.end());
    const std::vector<std::vector<Index>> loops{{0, 3, 2, 1},
                                                {4, 5, 6, 7},
                                                {0, 1, 5, 4},
                                                {1, 2, 6, 5},
                                                {2, 3, 7, 6},
                                                {3, 0, 4, 7}};
    for (std::vector<Index> loop : loops)
      {
        if (random != nullptr && (*random)() % 2 == 1)
          loop = {loop[0], loop[3], loop[2], loop[1]};
        cell.add_face(loop);
      }
    return cell;
  }

  inline std::vector<HalfSpace3>
  box_half_spaces(const std::array<Vector3, 8> &corners)
  {
    return hexahedron_cell(corners).half_spaces();
  }

  inline Vector3
  random_point(std::mt19937_64 &random, double lower, double upper)
  {
    std::uniform_real_distribution<double> coordinate(lower, upper);
    return {coordinate(random), coordinate(random), coordinate(random)};
  }

  // A tetrahedron with vertices in [lower, upper]^3 whose volume is not
  // tiny (at least 1 % of the cube's), so relative tolerances mean something.
  inline std::array<Vector3, 4>
  random_tetrahedron(std::mt19937_64 &random, double lower, double upper)
  {
    const double side = upper - lower;
    while (true)
      {
        std::array<Vector3, 4> t;
        for (Vector3 &x : t)
          x = random_point(random, lower, upper);
        if (std::abs(signed_volume(t[0], t[1], t[2], t[3])) >
            0.01 * side * side * side)
          return t;
      }
  }

  inline double
  relative_difference(double value, double reference, double scale)
  {
    return std::abs(value - reference) / scale;
  }
} // namespace fsci::transfer::geometry::test_support
