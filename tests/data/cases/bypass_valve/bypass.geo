// A channel [0, 0.2] x [0, 0.02] m split by a thin island (y = 0.01, 0.05 < x < 0.15) into two
// branches, a filter across the upper one and a by-pass valve across the lower one, both at
// x = 0.1 (internal curves embedded in the surface): physical groups inlet, outlet, walls,
// island (a baffle), filter, valve, fluid.
h = 0.005;
Point(1) = {0, 0, 0, h};
Point(2) = {0.1, 0, 0, h};
Point(3) = {0.2, 0, 0, h};
Point(4) = {0.2, 0.02, 0, h};
Point(5) = {0.1, 0.02, 0, h};
Point(6) = {0, 0.02, 0, h};
Point(7) = {0.05, 0.01, 0, h};
Point(8) = {0.1, 0.01, 0, h};
Point(9) = {0.15, 0.01, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Line(7) = {7, 8};
Line(8) = {8, 9};
Line(9) = {8, 5};
Line(10) = {2, 8};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Line{7, 8, 9, 10} In Surface{1};
Physical Curve("inlet") = {6};
Physical Curve("outlet") = {3};
Physical Curve("walls") = {1, 2, 4, 5};
Physical Curve("island") = {7, 8};
Physical Curve("filter") = {9};
Physical Curve("valve") = {10};
Physical Surface("fluid") = {1};
