// Cost of the narrow phase: a tetrahedron clipped by the six half-spaces of a
// hexahedral cell it overlaps, then its moments; and the 2D counterpart, a
// triangle clipped by the four half-planes of a quadrilateral. The pairs are
// the ones a broad phase hands over: random rotated boxes and random
// tetrahedra of about the same size whose bounding boxes overlap.
#include "transfer_lib/geometry/clipping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

using namespace fsci::transfer::geometry;

namespace
{
  struct Pair3
  {
    std::array<Vector3, 4>    tetrahedron;
    std::array<HalfSpace3, 6> cell;
  };

  struct Pair2
  {
    std::array<Vector2, 3>    triangle;
    std::array<HalfSpace2, 4> cell;
  };

  using Matrix3 = std::array<Vector3, 3>;

  Matrix3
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

  std::vector<Pair3>
  make_pairs_3d(int n, double tetrahedron_extent, std::mt19937_64 &random)
  {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Pair3>                     pairs;
    while (static_cast<int>(pairs.size()) < n)
      {
        const Matrix3        rotation = random_rotation(random);
        const Vector3        centre{unit(random), unit(random), unit(random)};
        const double         h           = 0.05;
        static constexpr int signs[8][3] = {{-1, -1, -1},
                                            {1, -1, -1},
                                            {1, 1, -1},
                                            {-1, 1, -1},
                                            {-1, -1, 1},
                                            {1, -1, 1},
                                            {1, 1, 1},
                                            {-1, 1, 1}};
        std::vector<double>  points;
        for (const auto &sign : signs)
          for (int i = 0; i < 3; ++i)
            {
              double x = centre[i];
              for (int j = 0; j < 3; ++j)
                x += rotation[i][j] * sign[j] * h;
              points.push_back(x);
            }
        const std::vector<fsci::transfer::Index> offsets{
          0, 4, 8, 12, 16, 20, 24};
        const std::vector<fsci::transfer::Index> loops{0, 3, 2, 1, 4, 5, 6, 7,
                                                       0, 1, 5, 4, 1, 2, 6, 5,
                                                       2, 3, 7, 6, 3, 0, 4, 7};
        const std::vector<fsci::transfer::Index> faces{0, 1, 2, 3, 4, 5};
        Pair3                                    pair;
        half_spaces_of_polyhedron(points.data(),
                                  offsets.data(),
                                  loops.data(),
                                  faces.data(),
                                  6,
                                  pair.cell.data());
        // A tetrahedron of the cell's size near it; keep it if the bounding
        // boxes overlap, as a broad phase would.
        for (Vector3 &x : pair.tetrahedron)
          for (int i = 0; i < 3; ++i)
            x[i] = centre[i] + tetrahedron_extent * (unit(random) - 0.5);
        bool overlap = true;
        for (int i = 0; i < 3; ++i)
          {
            double lower = 1e300, upper = -1e300;
            for (const Vector3 &x : pair.tetrahedron)
              {
                lower = std::min(lower, x[i]);
                upper = std::max(upper, x[i]);
              }
            double cell_lower = 1e300, cell_upper = -1e300;
            for (int p = 0; p < 8; ++p)
              {
                cell_lower = std::min(cell_lower, points[3 * p + i]);
                cell_upper = std::max(cell_upper, points[3 * p + i]);
              }
            overlap = overlap && lower <= cell_upper && cell_lower <= upper;
          }
        if (overlap)
          pairs.push_back(pair);
      }
    return pairs;
  }

  std::vector<Pair2>
  make_pairs_2d(int n, std::mt19937_64 &random)
  {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Pair2>                     pairs;
    for (int p = 0; p < n; ++p)
      {
        const double  angle = 6.283185307179586 * unit(random);
        const double  c = std::cos(angle), s = std::sin(angle), h = 0.05;
        const Vector2 centre{unit(random), unit(random)};
        const double  signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        Vector2       square[4];
        for (int i = 0; i < 4; ++i)
          square[i] = {centre[0] + h * (c * signs[i][0] - s * signs[i][1]),
                       centre[1] + h * (s * signs[i][0] + c * signs[i][1])};
        Pair2 pair;
        half_spaces_of_polygon(square, 4, pair.cell.data());
        for (Vector2 &x : pair.triangle)
          x = {centre[0] + 0.15 * (unit(random) - 0.5),
               centre[1] + 0.15 * (unit(random) - 0.5)};
        pairs.push_back(pair);
      }
    return pairs;
  }

  // CPU time of this thread, not wall time: other jobs on the machine then
  // cost cache, not the time they are scheduled in our place.
  double
  thread_seconds()
  {
    timespec now;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return now.tv_sec + 1e-9 * now.tv_nsec;
  }

  // Best of several repetitions, in microseconds per call.
  template <typename Work>
  double
  microseconds_per_call(int n_calls, int repetitions, Work &&work)
  {
    double best = 1e300;
    for (int r = 0; r < repetitions; ++r)
      {
        const double start = thread_seconds();
        work();
        best = std::min(best, 1e6 * (thread_seconds() - start) / n_calls);
      }
    return best;
  }
} // namespace

int
main()
{
  std::mt19937_64 random(12345);
  const int       n = 200000;

  const std::vector<Pair2> pairs_2d = make_pairs_2d(n, random);

  // The checksum keeps the work from being optimised away; the overlap says
  // how many pairs really intersect.
  double volume_sum = 0.0;
  int    n_overlap  = 0;
  auto   run_3d     = [&](const std::vector<Pair3> &pairs, int order) {
    volume_sum = 0.0;
    n_overlap  = 0;
    ClippedPolyhedron polyhedron;
    for (const Pair3 &pair : pairs)
      {
        const auto &t = pair.tetrahedron;
        polyhedron.set_tetrahedron(t[0], t[1], t[2], t[3]);
        bool non_empty = true;
        for (const HalfSpace3 &half_space : pair.cell)
          if (!(non_empty = polyhedron.clip(half_space)))
            break;
        if (non_empty)
          {
            const Moments3 m = polyhedron.moments(order);
            volume_sum += m.measure + m.first[0] + m.second[0];
            ++n_overlap;
          }
      }
  };

  std::printf("narrow phase, %d random tetrahedron/hexahedron pairs with "
              "overlapping bounding boxes (hexahedron side 0.1), thread CPU "
              "time, best of 10\n",
              n);
  // Vertices within a cube of side 0.1 (the cell's size) or 0.2 around the
  // cell centre.
  for (const double extent : {0.1, 0.2})
    {
      const std::vector<Pair3> pairs_3d = make_pairs_3d(n, extent, random);
      for (int order = 0; order <= 2; ++order)
        {
          const double us =
            microseconds_per_call(n, 10, [&] { run_3d(pairs_3d, order); });
          std::printf("  tet (extent %.1f) clipped by 6 hex half-spaces + "
                      "order-%d moments: %.3f us per pair (%.1f %% overlap, "
                      "checksum %.6e)\n",
                      extent,
                      order,
                      us,
                      100.0 * n_overlap / n,
                      volume_sum);
        }
    }

  double area_sum = 0.0;
  auto   run_2d   = [&] {
    area_sum = 0.0;
    ClippedPolygon polygon;
    for (const Pair2 &pair : pairs_2d)
      {
        const auto &t = pair.triangle;
        polygon.set_triangle(t[0], t[1], t[2]);
        bool non_empty = true;
        for (const HalfSpace2 &half_space : pair.cell)
          if (!(non_empty = polygon.clip(half_space)))
            break;
        if (non_empty)
          area_sum += polygon.moments(1).measure;
      }
  };
  const double us_2d = microseconds_per_call(n, 10, run_2d);
  std::printf("  triangle clipped by 4 quad half-planes + order-1 moments: "
              "%.3f us per pair (checksum %.6e)\n",
              us_2d,
              area_sum);
  return 0;
}
