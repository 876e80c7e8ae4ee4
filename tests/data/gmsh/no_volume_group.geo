// A meshed box with a surface group but no 3D physical group: nothing to make parts of.
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Line(1) = {1, 2};
s[] = Extrude {0, 1, 0} { Curve{1}; Layers{1}; Recombine; };
v[] = Extrude {0, 0, 1} { Surface{s[1]}; Layers{1}; Recombine; };
Physical Surface("bottom", 1) = {s[1]};
