// The unit square of geo_no_physical_groups/square.geo with its patches (inlet, outlet, wall) and
// a fourth group of dimension 1, 'spare', on a line 1 m to the right of the square: its two
// elements are meshed but none is a face of a fluid cell, so it makes no patch and no zone.
Point(1) = {0, 0, 0, 0.5};
Point(2) = {1, 0, 0, 0.5};
Point(3) = {1, 1, 0, 0.5};
Point(4) = {0, 1, 0, 0.5};
Point(5) = {2, 0, 0, 0.5};
Point(6) = {2, 1, 0, 0.5};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Line(5) = {5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("inlet") = {4};
Physical Curve("outlet") = {2};
Physical Curve("wall") = {1, 3};
Physical Curve("spare") = {5};
Physical Surface("fluid") = {1};
