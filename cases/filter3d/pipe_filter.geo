// The paper's filter-clogging case in 3D: a pipe of jet fuel, 25 mm in diameter and 10 cm long,
// along x, with an ideal filter disk across it at mid-length.
//
// Built as two cylinders [0, x_f] and [x_f, L] fused by BooleanFragments, so that the disk at
// x_f is one surface shared by both volumes: the internal face zone `filter`.
// Physical groups: inlet (x = 0), outlet (x = L), walls (the pipe's side), filter (the disk),
// fluid (both volumes). Tetrahedra of size h; frazil's mesh.size overrides h.

SetFactory("OpenCASCADE");

D = 0.025;     // m, pipe diameter
L = 0.1;       // m, pipe length
x_f = 0.05;    // m, filter position
h = 2.5e-3;    // m, element size: tetrahedra whose in-radius exceeds the particles' radius

Cylinder(1) = {0, 0, 0, x_f, 0, 0, D / 2};
Cylinder(2) = {x_f, 0, 0, L - x_f, 0, 0, D / 2};
BooleanFragments{ Volume{1, 2}; Delete; }{}

e = 1e-6;
inlet() = Surface In BoundingBox{-e, -D, -D, e, D, D};
outlet() = Surface In BoundingBox{L - e, -D, -D, L + e, D, D};
filter() = Surface In BoundingBox{x_f - e, -D, -D, x_f + e, D, D};
walls() = Surface{:};
walls() -= inlet();
walls() -= outlet();
walls() -= filter();

Physical Surface("inlet") = inlet();
Physical Surface("outlet") = outlet();
Physical Surface("walls") = walls();
Physical Surface("filter") = filter();
Physical Volume("fluid") = Volume{:};

Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
