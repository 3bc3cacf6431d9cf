# transfer_convergence: how fast the exact L2 projections of transfer_lib converge, and what
# they cost. A smooth analytic field lives on a rotated solid square (2D) / cube (3D) meshed
# by gmsh with unstructured triangles / tetrahedra, immersed in a hexahedral fluid box meshed
# by blockMesh. Cases = dims x resolutions x directions:
#   nodal_to_cellwise  solid P1 -> fluid P0 (the tool also reports the round trip P1 -> P0 -> P1)
#   cellwise_to_nodal  fluid P0 -> solid P1
#   nodal_to_nodal     solid P1 -> solid P1 on a second, non-matching mesh of the same region
kind: transfer_convergence
description: >
  L2 error against mesh size and against run time for the three projections of transfer_lib
  between non-matching 2D and 3D meshes.

geometry:
  fluid_box:
    lower: [0.0, 0.0, 0.0]
    upper: [1.0, 1.0, 1.0]
    thickness_2d: 0.05
  solid:
    center: [0.5, 0.5, 0.5]
    edge_length: 0.5
    rotation_degrees: 30.0
    rotation_axis: [1.0, 2.0, 3.0]
  second_solid:
    # Mesh size of the nodal_to_nodal target relative to the source: no node in common
    # except the corners.
    mesh_size_ratio: 0.77

numerics:
  field: smooth
  repeat: 3

sweep:
  dims: [2, 3]
  directions: [nodal_to_cellwise, cellwise_to_nodal, nodal_to_nodal]
  # Coarse to fine, halving h over every two steps. The finest 3D solid has about 6e4
  # tetrahedra, the finest 3D fluid box 40^3 hexahedra.
  resolutions:
    - {solid_mesh_size: 0.1,     fluid_cell_size: 0.1}
    - {solid_mesh_size: 0.0707,  fluid_cell_size: 0.0714}
    - {solid_mesh_size: 0.05,    fluid_cell_size: 0.05}
    - {solid_mesh_size: 0.0354,  fluid_cell_size: 0.0357}
    - {solid_mesh_size: 0.025,   fluid_cell_size: 0.025}

references:
  # Lower bounds of the observed L2 order. P0 approximates a smooth field to O(h); the
  # dual-basis P1 projection between two P1 spaces to O(h^2). P0 -> P1 and the round trip
  # P1 -> P0 -> P1 pass through P0 and are O(h) in general; on the uniform fluid grid they come
  # out higher before the asymptotic range (measured 1.3-1.6), which the lower bound allows.
  expected_order:
    nodal_to_cellwise: 1.0
    cellwise_to_nodal: 1.0
    nodal_to_nodal: 2.0
    round_trip: 1.0
  order_tolerance: 0.25
  max_conservation_defect: 1.0e-10

report:
  fit_points: 3
