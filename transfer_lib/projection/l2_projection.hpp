// The L2 projection between non-matching meshes, T = D^{-1} B.
//
// B is the mixed mass matrix integrated exactly over the intersection of the
// source and target cells; D is diagonal:
//   - P0 target (fluid cells): D_c = |c ∩ source domain|, so (T v)_c is the
//     mean of v over the covered part of c and T·1 = 1 on every covered cell;
//   - nodal target (P1/Q1): the multiplier space is the dual (biorthogonal)
//     basis psi_k of the target's nodal basis, element by element, so that the
//     mass matrix against it is diagonal and B_kj = ∫ psi_k phi_j.
// T moves intensive quantities (velocity, temperature); the transpose moves
// extensive ones (force, heat) so that their total is conserved exactly.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fsci::transfer
{
  // Compressed sparse rows; rows are target degrees of freedom, columns are
  // source degrees of freedom.
  struct SparseMatrix
  {
    Index n_rows = 0;
    Index n_cols = 0;
    std::vector<std::int64_t> row_offsets; // n_rows + 1
    std::vector<Index> columns;
    std::vector<double> values;

    std::int64_t
    nnz() const
    {
      return static_cast<std::int64_t>(values.size());
    }
    // y = A x for `components` interleaved components (x[j*components + d]).
    void
    multiply(const double *x, double *y, int components = 1) const;
    // y = A^T x for interleaved components.
    void
    multiply_transpose(const double *x, double *y, int components = 1) const;
  };

  struct ProjectionOptions
  {
    // Threads used by the assembly (candidate search and intersections).
    int threads = 2;
    // A target degree of freedom whose D entry is below this fraction of the
    // measure of its support (cell or nodal patch) is treated as uncovered:
    // its row of T is empty. Guards the division by a sliver overlap.
    double coverage_threshold = 1e-10;
  };

  // What the last assembly did, for benchmarks, logs and metrics.json.
  struct AssemblyStatistics
  {
    std::int64_t candidates = 0; // bounding-box pairs from the broad phase
    std::int64_t pairs = 0;      // pairs with an overlap of positive measure
    double broad_phase_seconds = 0.0;
    double intersection_seconds = 0.0; // clipping + integration
    double total_seconds = 0.0;
    int threads = 1;
    bool sparsity_reused = false; // last update() kept the sparsity pattern
  };

  enum class Space
  {
    nodal,    // P1 on simplices, Q1 on quadrilaterals/hexahedra/prisms
    cellwise  // P0
  };

  class L2Projection
  {
  public:
    // Solid nodal field -> fluid cell values (velocity, temperature, and the
    // covered fraction chi). Most used operator of a coupled step.
    static L2Projection
    nodal_to_cellwise(const FiniteElementMesh &source,
                      const PolyhedralMesh    &target,
                      const ProjectionOptions &options = {});
    // Fluid cell values -> solid nodal field (dual basis on the target).
    static L2Projection
    cellwise_to_nodal(const PolyhedralMesh     &source,
                      const FiniteElementMesh  &target,
                      const ProjectionOptions  &options = {});
    // Nodal -> nodal between two non-matching finite element meshes.
    static L2Projection
    nodal_to_nodal(const FiniteElementMesh &source,
                   const FiniteElementMesh &target,
                   const ProjectionOptions &options = {});

    L2Projection(L2Projection &&) noexcept;
    L2Projection &
    operator=(L2Projection &&) noexcept;
    ~L2Projection();

    // Rebuild for moved points of the finite element mesh (same topology:
    // the solid after a deformation). Keeps the memory and the sparsity
    // pattern when the set of intersecting pairs is unchanged; returns
    // whether it did (also in statistics().sparsity_reused).
    bool
    update_points(const std::vector<double> &finite_element_points);

    // target = T source, with `components` interleaved components.
    void
    apply(const double *source, double *target, int components = 1) const;
    std::vector<double>
    apply(const std::vector<double> &source, int components = 1) const;

    // source_side = T^T target_side. If target_side holds extensive values
    // (cell forces, nodal heat), the total is conserved: sum(T^T f) = sum(f)
    // over covered target dofs.
    void
    apply_transpose(const double *target_side,
                    double       *source_side,
                    int           components = 1) const;
    std::vector<double>
    apply_transpose(const std::vector<double> &target_side,
                    int                        components = 1) const;

    // B^T density: a target-side density (force per volume in each fluid
    // cell) integrated against the source basis; the conservative transfer
    // of a fluid reaction onto the solid nodes.
    std::vector<double>
    integrate_density(const std::vector<double> &target_density,
                      int                        components = 1) const;

    const SparseMatrix &
    coupling_matrix() const; // B
    const SparseMatrix &
    transfer_matrix() const; // T = D^{-1} B (rows of uncovered dofs empty)
    const std::vector<double> &
    diagonal() const; // D

    // P0 target only: chi_c = |c ∩ source| / |c|; empty otherwise.
    std::vector<double>
    covered_fraction() const;
    // Total measure of the intersection of the two domains.
    double
    overlap_measure() const;
    // Measure of the source domain that no target cell covers (a solid partly
    // outside the fluid box is legal; this says how much is outside).
    double
    uncovered_source_measure() const;
    // Number of target dofs with an empty row (uncovered).
    Index
    uncovered_target_dofs() const;
    // Warnings raised during assembly (no overlap at all, partial cover...).
    const std::vector<std::string> &
    warnings() const;
    const AssemblyStatistics &
    statistics() const;

    Space
    source_space() const;
    Space
    target_space() const;

  private:
    struct Implementation;
    explicit L2Projection(std::unique_ptr<Implementation> implementation);
    std::unique_ptr<Implementation> implementation;
  };
} // namespace fsci::transfer
