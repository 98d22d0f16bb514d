// The domain of disc_cubic.json for gmsh's own meshes: the same four cubic Bézier arcs
// (built-in kernel, Bezier curves through the same control points). Mesh size from the
// command line (-clmax H); bench/fem/convergence.py runs gmsh -2 -order N on it.
p = 0.5523;
Point(1) = {1, 0, 0};   Point(2) = {1, p, 0};   Point(3) = {p, 1, 0};   Point(4) = {0, 1, 0};
Point(5) = {-p, 1, 0};  Point(6) = {-1, p, 0};  Point(7) = {-1, 0, 0};
Point(8) = {-1, -p, 0}; Point(9) = {-p, -1, 0}; Point(10) = {0, -1, 0};
Point(11) = {p, -1, 0}; Point(12) = {1, -p, 0};
Bezier(1) = {1, 2, 3, 4};
Bezier(2) = {4, 5, 6, 7};
Bezier(3) = {7, 8, 9, 10};
Bezier(4) = {10, 11, 12, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("boundary") = {1, 2, 3, 4};
Physical Surface("disc") = {1};
