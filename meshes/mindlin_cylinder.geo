// Verification scene: Cattaneo–Mindlin partial slip of a rigid cylinder, R = 20 mm, on the pad
// rubber, plane strain. The tangential load breaks the symmetry of the Hertz half model, so this
// is the full block: 40 mm wide (x in [-W, W]) and 20 mm deep, with the same ids and the same
// element sizes as hertz_cylinder.geo. The cylinder is an analytic rigid surface of the demo.
// Units: metres. Block top at y = 0, centred on x = 0.
//
// Mesh: gmsh -2 -format msh22 mindlin_cylinder.geo -o mindlin_cylinder.msh
// Coarse (CI): add -setnumber n_fine 20 -setnumber n_coarse 15 -setnumber grading 1.2

DefineConstant[
  W        = {20e-3, Name "Block/half width [m]"},
  D        = {20e-3, Name "Block/depth [m]"},
  b        = {3e-3,  Name "Block/half side of the fine zone under the contact [m] (2.5 a)"},
  n_fine   = {60,    Name "Mesh/elements along each half side of the fine zone"},
  n_coarse = {40,    Name "Mesh/elements from the fine zone to the far sides"},
  grading  = {1.09,  Name "Mesh/growth of the element size away from the fine zone"}
];

// Six transfinite patches: fine [-b,b]x[-b,0] under the contact, graded outwards on the left,
// right and below.
Point(1) = {-W, 0, 0};
Point(2) = {-b, 0, 0};
Point(3) = {b, 0, 0};
Point(4) = {W, 0, 0};
Point(5) = {-W, -b, 0};
Point(6) = {-b, -b, 0};
Point(7) = {b, -b, 0};
Point(8) = {W, -b, 0};
Point(9) = {-W, -D, 0};
Point(10) = {-b, -D, 0};
Point(11) = {b, -D, 0};
Point(12) = {W, -D, 0};
// Horizontal lines. The graded ones start at the fine zone so that one progression grows them
// all outwards.
Line(1) = {2, 1};   // top, graded to the left
Line(2) = {2, 3};   // top, fine: contact with the cylinder
Line(3) = {3, 4};   // top, graded to the right
Line(4) = {6, 5};
Line(5) = {6, 7};
Line(6) = {7, 8};
Line(7) = {10, 9};  // floor
Line(8) = {10, 11}; // floor
Line(9) = {11, 12}; // floor
// Vertical lines: uniform over the fine depth b, graded below it.
Line(10) = {1, 5};  // left wall
Line(11) = {2, 6};
Line(12) = {3, 7};
Line(13) = {4, 8};  // right wall
Line(14) = {5, 9};  // left wall
Line(15) = {6, 10};
Line(16) = {7, 11};
Line(17) = {8, 12}; // right wall
// Anticlockwise loops, like the other scenes: every cell has a positive area as read.
Curve Loop(1) = {-4, -11, 1, 10};
Curve Loop(2) = {5, -12, -2, 11};
Curve Loop(3) = {6, -13, -3, 12};
Curve Loop(4) = {-7, -15, 4, 14};
Curve Loop(5) = {8, -16, -5, 15};
Curve Loop(6) = {9, -17, -6, 16};
Plane Surface(1) = {1};
Plane Surface(2) = {2};
Plane Surface(3) = {3};
Plane Surface(4) = {4};
Plane Surface(5) = {5};
Plane Surface(6) = {6};
Transfinite Curve {2, 5, 8} = 2 * n_fine + 1;
Transfinite Curve {10, 11, 12, 13} = n_fine + 1;
Transfinite Curve {1, 3, 4, 6, 7, 9, 14, 15, 16, 17} = n_coarse + 1 Using Progression grading;  // all run away from the fine zone
Transfinite Surface {1, 2, 3, 4, 5, 6};
Recombine Surface {1, 2, 3, 4, 5, 6};

Physical Surface("pad", 2) = {1, 2, 3, 4, 5, 6};
Physical Curve("container_floor", 11) = {7, 8, 9};
Physical Curve("container_wall", 12) = {10, 14, 13, 17};
Physical Curve("pad_top", 15) = {1, 2, 3};
