// Cook's membrane in metres: the trapezoid (0,0), (48,44), (48,60), (0,44) mm
// as N x N structured quadrilaterals (transfinite, so the nodes are those of
// the bilinear map of the unit square). The left edge "clamped", the right
// edge "loaded" (the shear traction), "bottom" and "top" free; the body
// "membrane". Generate the mesh with
//   gmsh -2 -setnumber N 4 -format msh41 cook_membrane.geo -o cook_membrane_4.msh
DefineConstant[ N = {4, Min 1, Max 256, Step 1, Name "Elements per edge"} ];
Point(1) = {0, 0, 0};
Point(2) = {0.048, 0.044, 0};
Point(3) = {0.048, 0.060, 0};
Point(4) = {0, 0.044, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve {1, 2, 3, 4} = N + 1;
Transfinite Surface {1} = {1, 2, 3, 4};
Recombine Surface {1};
Physical Surface("membrane", 1) = {1};
Physical Curve("clamped", 2) = {4};
Physical Curve("loaded", 3) = {2};
Physical Curve("bottom", 4) = {1};
Physical Curve("top", 5) = {3};
