#include "transfer_lib/projection/l2_projection.hpp"

#include <algorithm>

namespace fsci::transfer
{
  namespace
  {
    // The number of components is a template parameter for the common
    // cases so that the inner loop over them unrolls and the row loop
    // streams the matrix once: the product is bound by memory bandwidth.
    template <int components>
    void
    multiply_fixed(const SparseMatrix &matrix, const double *x, double *y)
    {
      const std::int64_t *offsets = matrix.row_offsets.data();
      const Index        *columns = matrix.columns.data();
      const double       *values  = matrix.values.data();
      for (Index row = 0; row < matrix.n_rows; ++row)
        {
          double sum[components] = {};
          for (std::int64_t k = offsets[row]; k < offsets[row + 1]; ++k)
            {
              const double *source =
                x + static_cast<std::int64_t>(columns[k]) * components;
              for (int c = 0; c < components; ++c)
                sum[c] += values[k] * source[c];
            }
          for (int c = 0; c < components; ++c)
            y[static_cast<std::int64_t>(row) * components + c] = sum[c];
        }
    }

    template <int components>
    void
    multiply_transpose_fixed(const SparseMatrix &matrix,
                             const double       *x,
                             double             *y)
    {
      std::fill(y,
                y + static_cast<std::int64_t>(matrix.n_cols) * components,
                0.0);
      const std::int64_t *offsets = matrix.row_offsets.data();
      const Index        *columns = matrix.columns.data();
      const double       *values  = matrix.values.data();
      for (Index row = 0; row < matrix.n_rows; ++row)
        {
          double here[components];
          for (int c = 0; c < components; ++c)
            here[c] = x[static_cast<std::int64_t>(row) * components + c];
          for (std::int64_t k = offsets[row]; k < offsets[row + 1]; ++k)
            {
              double *target =
                y + static_cast<std::int64_t>(columns[k]) * components;
              for (int c = 0; c < components; ++c)
                target[c] += values[k] * here[c];
            }
        }
    }

    void
    multiply_any(const SparseMatrix &matrix,
                 const double       *x,
                 double             *y,
                 int                 components)
    {
      for (Index row = 0; row < matrix.n_rows; ++row)
        {
          double *result = y + static_cast<std::int64_t>(row) * components;
          std::fill(result, result + components, 0.0);
          for (std::int64_t k = matrix.row_offsets[row];
               k < matrix.row_offsets[row + 1];
               ++k)
            for (int c = 0; c < components; ++c)
              result[c] +=
                matrix.values[k] *
                x[static_cast<std::int64_t>(matrix.columns[k]) * components +
                  c];
        }
    }

    void
    multiply_transpose_any(const SparseMatrix &matrix,
                           const double       *x,
                           double             *y,
                           int                 components)
    {
      std::fill(y,
                y + static_cast<std::int64_t>(matrix.n_cols) * components,
                0.0);
      for (Index row = 0; row < matrix.n_rows; ++row)
        for (std::int64_t k = matrix.row_offsets[row];
             k < matrix.row_offsets[row + 1];
             ++k)
          for (int c = 0; c < components; ++c)
            y[static_cast<std::int64_t>(matrix.columns[k]) * components + c] +=
              matrix.values[k] *
              x[static_cast<std::int64_t>(row) * components + c];
    }
  } // namespace

  void
  SparseMatrix::multiply(const double *x, double *y, int components) const
  {
    switch (components)
      {
        case 1:
          return multiply_fixed<1>(*this, x, y);
        case 2:
          return multiply_fixed<2>(*this, x, y);
        case 3:
          return multiply_fixed<3>(*this, x, y);
        default:
          return multiply_any(*this, x, y, components);
      }
  }

  void
  SparseMatrix::multiply_transpose(const double *x,
                                   double       *y,
                                   int           components) const
  {
    switch (components)
      {
        case 1:
          return multiply_transpose_fixed<1>(*this, x, y);
        case 2:
          return multiply_transpose_fixed<2>(*this, x, y);
        case 3:
          return multiply_transpose_fixed<3>(*this, x, y);
        default:
          return multiply_transpose_any(*this, x, y, components);
      }
  }
} // namespace fsci::transfer
