// Two separate boxes a x a x a (m): a hexahedral one at the origin (part 1) and a tetrahedral one
// at x = 2a (part 2), which share no node. Segment set 3: the tetrahedral box's face x = 3a.
a = 0.01; e = 1e-6;
Mesh.MeshSizeMax = a / 3;
Point(1) = {0, 0, 0};
Point(2) = {a, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = 4;
s[] = Extrude {0, a, 0} { Curve{1}; Layers{3}; Recombine; };
v[] = Extrude {0, 0, a} { Surface{s[1]}; Layers{3}; Recombine; };
Point(11) = {2 * a, 0, 0};
Point(12) = {3 * a, 0, 0};
Line(11) = {11, 12};
t[] = Extrude {0, a, 0} { Curve{11}; };
w[] = Extrude {0, 0, a} { Surface{t[1]}; };
Physical Volume("hex box", 1) = {v[1]};
Physical Volume("tet box", 2) = {w[1]};
Physical Surface("tet box x = 3a", 3) =
  Surface In BoundingBox{3 * a - e, -e, -e, 3 * a + e, a + e, a + e};
Physical Surface("tet box skin", 4) =
  Surface In BoundingBox{2 * a - e, -e, -e, 3 * a + e, a + e, a + e};
