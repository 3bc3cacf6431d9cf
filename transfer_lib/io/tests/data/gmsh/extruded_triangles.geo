// Square [0,1]^2 of triangles extruded one layer to z = 0.05: the prisms of
// a one-cell-thick OpenFOAM mesh (converted with gmshToFoam).
lc = 0.4;
Point(1) = {0, 0, 0, lc}; Point(2) = {1, 0, 0, lc};
Point(3) = {1, 1, 0, lc}; Point(4) = {0, 1, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
layer[] = Extrude {0, 0, 0.05} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("frontAndBack") = {1, layer[0]};
Physical Surface("sides") = {layer[2], layer[3], layer[4], layer[5]};
Physical Volume("fluid") = {layer[1]};
