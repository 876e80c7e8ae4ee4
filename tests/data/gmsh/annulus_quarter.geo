// A quarter of an annular cylinder, ri < r < ro, 0 < z < h (m): the rectangle in the xz plane,
// meshed with quadrangles, revolved by 90 degrees about z in m recombined layers: hexahedra only.
// Groups: the volume (part 1), the outer cylinder (segment set 2), the inner one (3), the bottom
// z = 0 (4), every boundary face (5).
DefineConstant[ m = {12, Name "Parameters/m"} ];
ri = 0.01; ro = 0.02; h = 0.03; nr = 4; nz = 6;
Point(1) = {ri, 0, 0};
Point(2) = {ro, 0, 0};
Point(3) = {ro, 0, h};
Point(4) = {ri, 0, h};
Line(1) = {1, 2}; // bottom
Line(2) = {2, 3}; // outer
Line(3) = {3, 4}; // top
Line(4) = {4, 1}; // inner
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = nr + 1;
Transfinite Curve{2, 4} = nz + 1;
Transfinite Surface{1};
Recombine Surface{1};
// out[0] the end face, out[1] the volume, out[2..5] the faces swept by lines 1..4.
out[] = Extrude { {0, 0, 1}, {0, 0, 0}, Pi / 2 } { Surface{1}; Layers{m}; Recombine; };
Physical Volume("sleeve", 1) = {out[1]};
Physical Surface("outer", 2) = {out[3]};
Physical Surface("inner", 3) = {out[5]};
Physical Surface("bottom", 4) = {out[2]};
Physical Surface("closed", 5) = {1, out[0], out[2], out[3], out[4], out[5]};
