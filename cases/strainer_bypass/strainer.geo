// A 2D strainer with a by-pass (cases/strainer_bypass): a channel [0, 0.1] x [0, 0.02] m split
// by a thin island (y = 0.01, 0.03 < x < 0.08) into two branches; the screen across the upper
// branch and the by-pass valve across the lower one, both at x = 0.055 (internal curves
// embedded in the surface). Physical groups: inlet, outlet, walls, island (a baffle), screen,
// valve, fluid. Triangles of 1.5 mm: their in-radius (0.43 mm) is above the particles' 0.25 mm.
h = 1.5e-3;
Point(1) = {0, 0, 0, h};
Point(2) = {0.055, 0, 0, h};
Point(3) = {0.1, 0, 0, h};
Point(4) = {0.1, 0.02, 0, h};
Point(5) = {0.055, 0.02, 0, h};
Point(6) = {0, 0.02, 0, h};
Point(7) = {0.03, 0.01, 0, h};
Point(8) = {0.055, 0.01, 0, h};
Point(9) = {0.08, 0.01, 0, h};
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
Physical Curve("screen") = {9};
Physical Curve("valve") = {10};
Physical Surface("fluid") = {1};
