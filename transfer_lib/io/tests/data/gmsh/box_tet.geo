// Box [0,1]x[0,0.5]x[0,0.25] of tetrahedra.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 0.5, 0.25};
MeshSize{PointsOf{Volume{1};}} = 0.3;
Physical Volume("block", 5) = {1};
