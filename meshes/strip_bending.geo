// Default scene of the rubber-pad demo: plane-strain half model of a strip bent over a rigid
// punch by a polyurethane pad in a rigid container (thesis §7.2). See meshes/README.md.
// Units: metres. Symmetry axis x = 0; the strip lies on the pad, its lower face at y = 0.
// The punch (nose radius 19 mm) is an analytic rigid surface of the demo, not meshed here.
//
// Mesh: gmsh -2 -format msh22 strip_bending.geo -o strip_bending.msh (first-order quads; the
// demo's FE_Q(2) gives the quadratic elements, since GridIn::read_msh reads first-order cells).

// Strip and pad are separate bodies that touch along y = 0: they must not share points, curves
// or mesh nodes, so the built-in kernel must not merge coincident entities.
Geometry.AutoCoherence = 0;

DefineConstant[
  t        = {0.7e-3, Name "Strip/thickness [m]"},
  L        = {50e-3,  Name "Strip/half length [m]"},
  n_thick  = {4,      Name "Strip/elements through the thickness"},
  n_length = {50,     Name "Strip/elements along the half length"},
  W        = {60e-3,  Name "Pad/half width [m]"},
  D        = {50e-3,  Name "Pad/depth [m]"},
  n_pad_x  = {30,     Name "Pad/elements across the half width"},
  n_pad_y  = {15,     Name "Pad/elements through the depth"},
  grading  = {1.08,   Name "Pad/growth of the element height from the top down"}
];

// ---- strip (material id 1): [0, L] x [0, t]
Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, t, 0};
Point(4) = {0, t, 0};
Line(1) = {1, 2};  // lower face: contact with the pad
Line(2) = {2, 3};  // free end
Line(3) = {3, 4};  // upper face: contact with the punch
Line(4) = {4, 1};  // symmetry
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve {1, 3} = n_length + 1;
Transfinite Curve {2, 4} = n_thick + 1;
Transfinite Surface {1};
Recombine Surface {1};

// ---- pad (material id 2): [0, W] x [-D, 0], inside a rigid container (floor and wall)
Point(11) = {0, -D, 0};
Point(12) = {W, -D, 0};
Point(13) = {W, 0, 0};
Point(14) = {0, 0, 0};
Line(11) = {11, 12};  // container floor
Line(12) = {12, 13};  // container wall
Line(13) = {13, 14};  // pad top: contact with the strip, free surface beyond it
Line(14) = {14, 11};  // symmetry
Curve Loop(2) = {11, 12, 13, 14};
Plane Surface(2) = {2};
Transfinite Curve {11, 13} = n_pad_x + 1;
// Fine at the top, where the strip presses and the rubber folds round the punch.
Transfinite Curve {12} = n_pad_y + 1 Using Progression 1 / grading;  // runs upwards
Transfinite Curve {14} = n_pad_y + 1 Using Progression grading;      // runs downwards
Transfinite Surface {2};
Recombine Surface {2};

// ---- ids read by GridIn::read_msh: material ids (surfaces), boundary ids (curves)
Physical Surface("strip", 1) = {1};
Physical Surface("pad", 2) = {2};
Physical Curve("symmetry", 10) = {4, 14};
Physical Curve("container_floor", 11) = {11};
Physical Curve("container_wall", 12) = {12};
Physical Curve("strip_top", 13) = {3};
Physical Curve("strip_bottom", 14) = {1};
Physical Curve("pad_top", 15) = {13};
Physical Curve("free_edge", 16) = {2};
