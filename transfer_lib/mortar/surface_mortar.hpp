// The surface mortar operator for frictionless contact (dual mortar method,
// Wohlmuth 2000; Popp et al. 2010; Planta et al. 2019).
//
// Two boundary surfaces in the current (deformed) configuration: the slave
// side carries the Lagrange multiplier in the dual basis psi_k, biorthogonal
// to its nodal basis phi_k, so that the slave mass matrix D is diagonal; the
// master side carries its nodal basis phi_j^m. The operator gives
//   D_kk     = ∫ phi_k                       (see DualBasisDomain)
//   M_kj     = ∫_{Γ_s ∩ proj Γ_m} psi_k (phi_j^m ∘ projection)
//   g~_k     = ∫_{Γ_s ∩ proj Γ_m} psi_k g,   g(x) = n_K · (x_m(x) - x)
//   T        = D^{-1} M        (master nodal values -> slave nodal values)
// and the nodal normals n_k, the quantities of the semismooth Newton method:
// the non-penetration condition at slave node k is g~_k >= 0, linearised for
// displacement increments as D_kk n_k · (du_k - (T du_m)_k) <= g~_k, and the
// contact force on the master nodes is -T^T of the slave nodal forces.
//
// Projection. Every slave cell K has a plane (2D: its line) with the unit
// normal n_K: the cell's own plane for segments and triangles, the mean plane
// of the four nodes for quadrilaterals (normal along the cross product of the
// diagonals). A master cell is projected onto that plane along n_K and
// clipped against the projected slave cell; a slave point x and its master
// point x_m = x + g n_K share their projection. The same direction n_K is
// used for the segmentation, for the evaluation of the master basis and for
// the gap, so the three are consistent: every quadrature point of the
// overlap has its master point inside the master cell. The gap g is the
// signed distance along n_K (positive: open, negative: penetration).
#pragma once

#include "transfer_lib/mesh/mesh.hpp"
#include "transfer_lib/projection/l2_projection.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fsci::transfer
{
  // A first order boundary surface given by plain arrays, with its own node
  // numbering.
  //
  // Orientation: the cells are oriented so that their normal points out of
  // the body whose boundary they are.
  //   2D: segments (2 nodes). Traversing the body's boundary counter-clockwise
  //       (body on the left), a segment a -> b has the outward normal
  //       (dy, -dx) / length with (dx, dy) = b - a.
  //   3D: triangles (3 nodes) and quadrilaterals (4 nodes, a loop, bilinear
  //       Q1 map in the gmsh/VTK order), counter-clockwise seen from outside
  //       the body: the outward normal is along (x1 - x0) x (x2 - x0) for a
  //       triangle and (x2 - x0) x (x3 - x1) for a quadrilateral.
  // The contact partner's outward normal points the other way: a master cell
  // is only paired with a slave cell that it faces (n_master · n_slave < 0).
  struct SurfaceMesh
  {
    int                 dim = 0; // 2 or 3; points have `dim` coordinates
    std::vector<double> points;  // dim * n_nodes
    std::vector<Index>  cell_offsets{0}; // n_cells + 1, into cell_nodes
    std::vector<Index>  cell_nodes;
    // Optional: for each surface node, the node of the volume mesh it is
    // (e.g. a deal.II support point index). Empty, or n_nodes entries. Not
    // used by the assembly; carried for the caller's scatter to the volume.
    std::vector<Index> volume_node_ids;
    std::string        name = "surface"; // used in error messages

    Index
    n_nodes() const
    {
      return dim == 0 ? 0 : static_cast<Index>(points.size() / dim);
    }
    Index
    n_cells() const
    {
      return cell_offsets.empty() ? 0 :
                                    static_cast<Index>(cell_offsets.size() - 1);
    }
    int
    n_cell_nodes(Index cell) const
    {
      return cell_offsets[cell + 1] - cell_offsets[cell];
    }
    const Index *
    nodes_of(Index cell) const
    {
      return cell_nodes.data() + cell_offsets[cell];
    }

    void
    add_cell(const std::vector<Index> &nodes);
  };

  // Checks a surface before any work starts: dimension 2 or 3, a non-empty
  // list of cells, consistent offsets, 2 nodes per cell in 2D and 3 or 4 in
  // 3D, node indices in range, no NaN or infinite coordinate, no degenerate
  // cell (zero length or area, repeated nodes, collinear triangle, inverted,
  // non-convex or folded quadrilateral, relative to the cell's size), and a
  // volume_node_ids array of the right length. Throws InputError naming the
  // surface, the cell or node, and the reason.
  void
  validate(const SurfaceMesh &surface);

  // Reorders the nodes of every cell so that its normal points away from
  // inside_points[cell] (dim coordinates per cell: a point inside the body
  // next to the cell, e.g. the centre of the volume cell that the face
  // belongs to), for callers whose faces come unoriented (deal.II's do).
  // Quadrilaterals must already be loops: deal.II's face vertices 0, 1, 2, 3
  // (lexicographic) are the loop 0, 1, 3, 2. Validates the surface first;
  // throws InputError naming the cell if its inside point lies in its plane.
  void
  orient_cells_outward(SurfaceMesh               &surface,
                       const std::vector<double> &inside_points);

  // Area-weighted nodal normals n_k = Σ_K |K| n_K / |Σ_K |K| n_K| over the
  // cells K adjacent to node k (the sum of the cells' area vectors; a
  // quadrilateral's area vector is half the cross product of its diagonals).
  // dim values per node; a node in no cell gets the zero vector.
  std::vector<double>
  nodal_normals(const SurfaceMesh &surface);

  // An orthogonal dim x dim matrix (row-major, dim * dim entries) whose first
  // row is the unit vector `normal`, built from a Householder reflection:
  // O n = e_1, so the first component of O u is the normal part n · u and the
  // remaining ones are tangential. The rotation of the slave nodal
  // displacements in which the contact condition becomes a bound on a single
  // component. `normal` must have unit length (InputError otherwise).
  std::vector<double>
  householder_frame(const double *normal, int dim);

  // The dual basis of one slave cell over the whole cell, biorthogonal to
  // the cell's nodal basis: psi_k = Σ_l A_kl phi_l with A = D_K M_K^{-1},
  // D_K = diag(∫_K phi_k), (M_K)_kl = ∫_K phi_k phi_l, so that
  // ∫_K psi_k phi_l = δ_kl ∫_K phi_k. Returns A row-major (n x n for a cell
  // of n nodes). The integrals use Gauss rules exact for polynomials of
  // degree 2 on segments, max(2, quadrature_degree) on triangles and
  // max(2, quadrature_degree) + 2 on quadrilaterals (whose surface Jacobian
  // is not constant): exact for segments, triangles and planar
  // quadrilaterals of any shape. Throws InputError for a cell out of range.
  std::vector<double>
  dual_basis_coefficients(const SurfaceMesh &surface,
                          Index              cell,
                          int                quadrature_degree = 4);

  // Where the slave dual basis is biorthogonal.
  enum class DualBasisDomain
  {
    // Standard: psi_k = D_K M_K^{-1} phi on the whole slave cell K, D_kk =
    // ∫_{supp phi_k} phi_k. On a slave node whose support is only partly
    // covered by the master projection, Σ_j M_kj < D_kk (T does not
    // reproduce constants there): see MortarOperator::covered_fraction.
    whole_cell,
    // The biorthogonality is enforced on the covered part of each slave cell
    // only (Cichosz and Bischoff 2011): D_kk = ∫_{covered} phi_k and
    // Σ_j M_kj = D_kk on every slave node with a master projection, at the
    // price of larger dual basis coefficients on slightly covered cells.
    covered_part
  };

  struct MortarOptions
  {
    // The largest normal distance, gap or penetration, at which a master
    // cell is seen: the broad phase sweeps each slave cell's bounding box by
    // ±search_distance along the cell normal and keeps the master cells
    // whose bounding boxes meet it. (A master cell seen in part contributes
    // all of its overlap.) Negative: automatic, twice the largest cell
    // diameter of either surface.
    double search_distance = -1.0;
    // Degree of polynomials integrated exactly on each clipped piece (2D:
    // Gauss-Legendre on the overlap interval; 3D: triangle rules on a fan of
    // the clipped polygon), 1 to 8 (InputError otherwise). The integrands
    // are polynomial of degree 2 (P1 on P1) to 4 (Q1 on Q1,
    // parallelograms); curved and distorted cells are integrated to this
    // degree.
    int             quadrature_degree = 4;
    DualBasisDomain dual_basis_domain = DualBasisDomain::whole_cell;
    // A slave node whose covered fraction is below this value is not a
    // contact candidate: its rows of M, T and g~ are left empty (zero).
    // Guards the division by D_kk of a sliver overlap in covered_part mode.
    double coverage_threshold = 1e-10;
    // At least 1 (InputError otherwise).
    int threads = 2;
  };

  struct MortarStatistics
  {
    std::int64_t candidates = 0; // slave-master pairs from the broad phase
    std::int64_t pairs      = 0; // pairs with an overlap of positive measure
    double       seconds    = 0.0;
    int          threads    = 1;
  };

  struct MortarOperator
  {
    int   dim            = 0;
    Index n_slave_nodes  = 0;
    Index n_master_nodes = 0;

    // D_kk, one per slave node.
    std::vector<double> dual_diagonal;
    // M: slave nodes x master nodes, CSR, columns sorted in each row.
    SparseMatrix mortar_matrix;
    // T = D^{-1} M, same pattern: (T u_m)_k is the master field seen at
    // slave node k; T^T moves slave nodal forces to the master conservatively
    // (Σ_j (T^T f)_j = Σ_k f_k Σ_j T_kj, = Σ_k f_k where the row sums are 1).
    SparseMatrix transfer_matrix;
    // g~_k = ∫ psi_k g, one per slave node (zero for non-candidates).
    std::vector<double> weighted_gap;
    // Area-weighted nodal normals of the slave surface, dim per node.
    std::vector<double> normals;
    // ∫_{covered} phi_k / ∫_{supp phi_k} phi_k per slave node, in [0, 1]: the
    // fraction of the node's support with a master projection.
    std::vector<double> covered_fraction;
    // Slave nodes with a master projection (covered_fraction above the
    // threshold), sorted: the candidates for the active set.
    std::vector<Index> candidate_nodes;
    // |Γ_s ∩ proj Γ_m|, measured on the slave surface.
    double overlap_area = 0.0;
    // Measure of the slave surface.
    double slave_area = 0.0;

    std::vector<std::string> warnings; // no overlap at all, skipped cells
    MortarStatistics         statistics;
  };

  // Assembles the mortar operator of `slave` against `master` in their
  // current configuration. Both surfaces are validated first (InputError);
  // they must have the same dimension. No overlap at all is legal: M and T
  // are empty (all rows), no node is a candidate and a warning says so.
  MortarOperator
  assemble_mortar_operator(const SurfaceMesh   &slave,
                           const SurfaceMesh   &master,
                           const MortarOptions &options = {});
} // namespace fsci::transfer
