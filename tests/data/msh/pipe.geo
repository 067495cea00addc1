// Pipe D = 1, L = 1 along x, as two cylinders sharing the filter disk x = 0.4 (both volumes in
// the one "fluid" group); h = 0.4. Regenerate: gmsh -3 pipe.geo -format msh41 -o pipe.msh
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0.4, 0, 0, 0.5};
Cylinder(2) = {0.4, 0, 0, 0.6, 0, 0, 0.5};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.MeshSizeMax = 0.4;
Mesh.MeshSizeFromPoints = 0;
inl[] = Surface In BoundingBox{-0.01, -1, -1, 0.01, 1, 1};
out[] = Surface In BoundingBox{0.99, -1, -1, 1.01, 1, 1};
fil[] = Surface In BoundingBox{0.39, -1, -1, 0.41, 1, 1};
walls[] = Surface{:};
walls[] -= inl[];
walls[] -= out[];
walls[] -= fil[];
Physical Surface("inlet") = inl[];
Physical Surface("outlet") = out[];
Physical Surface("filter") = fil[];
Physical Surface("wall_side") = walls[];
Physical Volume("fluid") = {1, 2};
