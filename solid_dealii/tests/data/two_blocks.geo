// Two unit squares side by side, [0,1]x[0,1] and [1,2]x[0,1], 4 x 4 quads
// each, two bodies and three named boundaries. Regenerate the mesh with
//   gmsh -2 two_blocks.geo -o two_blocks.msh
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {2, 0, 0};
Point(4) = {2, 1, 0};
Point(5) = {1, 1, 0};
Point(6) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6};
Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7};
Plane Surface(2) = {2};
Transfinite Curve {1, 2, 3, 4, 5, 6, 7} = 5;
Transfinite Surface {1};
Transfinite Surface {2};
Recombine Surface {1, 2};
Physical Surface("left_block", 1) = {1};
Physical Surface("right_block", 2) = {2};
Physical Curve("left", 3) = {6};
Physical Curve("bottom", 4) = {1, 2};
Physical Curve("right", 5) = {3};
