// Box [0, 1] x [0, 1] x [0, 0.5]: the base is split at x = 0.5 into a transfinite quad half
// and a triangulated half, extruded in 2 layers, giving hexahedra and prisms.
// Regenerate: gmsh -3 box_hex_prism.geo -format msh41 -o box_hex_prism.msh
SetFactory("Built-in");
Point(1) = {0, 0, 0, 0.5}; Point(2) = {0.5, 0, 0, 0.5}; Point(3) = {1, 0, 0, 0.5};
Point(4) = {1, 1, 0, 0.5}; Point(5) = {0.5, 1, 0, 0.5}; Point(6) = {0, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6};
Line(6) = {6, 1}; Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};
Transfinite Curve{1, 7, 5, 6} = 3; Transfinite Surface{1}; Recombine Surface{1};
out1[] = Extrude {0, 0, 0.5} { Surface{1}; Layers{2}; Recombine; };
out2[] = Extrude {0, 0, 0.5} { Surface{2}; Layers{2}; Recombine; };
// out[0] top, out[1] volume, out[2..] sides in the order of the loop curves.
Physical Surface("inlet") = {out1[5]};             // x = 0 (curve 6)
Physical Surface("outlet") = {out2[3]};            // x = 1 (curve 3)
Physical Surface("wall") = {1, 2, out1[0], out2[0], out1[2], out1[4], out2[2], out2[4]};
Physical Volume("fluid") = {out1[1], out2[1]};
