// A box Lx x Ly x Lz (m) of nx x ny x nz hexahedra: a line extruded twice with recombined layers.
// Groups: the volume (part 1), its six faces (segment set 11), the face x = Lx (12), the face
// z = 0 (13), the edge x = y = 0 (node set 21), the corner at the origin (node set 31).
DefineConstant[
  Lx = {0.1, Name "Parameters/Lx"}, Ly = {0.05, Name "Parameters/Ly"},
  Lz = {0.02, Name "Parameters/Lz"}, nx = {5, Name "Parameters/nx"}
];
ny = 4; nz = 2; e = 1e-6;
Point(1) = {0, 0, 0};
Point(2) = {Lx, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = nx + 1;
s[] = Extrude {0, Ly, 0} { Curve{1}; Layers{ny}; Recombine; };
v[] = Extrude {0, 0, Lz} { Surface{s[1]}; Layers{nz}; Recombine; };
Physical Volume("block", 1) = {v[1]};
Physical Surface("skin", 11) = Surface In BoundingBox{-e, -e, -e, Lx + e, Ly + e, Lz + e};
Physical Surface("x = Lx", 12) = Surface In BoundingBox{Lx - e, -e, -e, Lx + e, Ly + e, Lz + e};
Physical Surface("bottom", 13) = Surface In BoundingBox{-e, -e, -e, Lx + e, Ly + e, e};
Physical Curve("z axis edge", 21) = Curve In BoundingBox{-e, -e, -e, e, e, Lz + e};
Physical Point("origin", 31) = Point In BoundingBox{-e, -e, -e, e, e, e};
