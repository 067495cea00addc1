// Channel whose internal curve x = 1 is in a patch-named group "wall_mid". Regenerate:
// gmsh -2 patch_inside.geo -format msh41 -o patch_inside.msh
SetFactory("Built-in");
L = 2; H = 1; h = 0.25; xf = 1.0;
Point(1) = {0, 0, 0, h}; Point(2) = {xf, 0, 0, h}; Point(3) = {L, 0, 0, h};
Point(4) = {L, H, 0, h}; Point(5) = {xf, H, 0, h}; Point(6) = {0, H, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6};
Line(6) = {6, 1}; Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};
Physical Curve("inlet") = {6};
Physical Curve("outlet") = {3};
Physical Curve("wall") = {1, 2, 4, 5};
Physical Curve("wall_mid") = {7};
Physical Surface("fluid") = {1, 2};
