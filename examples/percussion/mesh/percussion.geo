// koppla: the FE model of the hydraulic percussion unit (Andersson et al., SICFP'17, section 4):
// a quarter model (y >= 0, z >= 0; symmetry planes y = 0 and z = 0) of the main piston, the control
// valve, their liners and the housing, all coaxial on the x axis; x points from the valve to the
// piston and on to the tool. `koppla fe mesh percussion.geo -o percussion_mesh.k` meshes it and writes
// its physical groups as parts, segment sets and node sets (README.md beside it; Case 1 and Case 2
// include the deck). Open it in Gmsh's GUI to look at it; change a parameter with
// `koppla fe mesh ... --set NAME=VALUE` (or Gmsh's -setnumber).
//
// Every part is a solid of revolution with a bore, so the swept parts (piston, valve, liners, tool)
// are pure hexahedra: their x-r profile is a grid of rectangles (transfinite, recombined) revolved by
// 90 degrees in NT layers; the housing is revolved without layers and meshed with tetrahedra.
//
// The areas come from the paper's Table 2 (PERCUSSION.md section 1): the pressurised annuli of the
// piston (A: 6.7e-4 m^2, B: 1.96e-4 m^2) and of the valve (C: 1.98e-4 m^2, D: 2.39e-4 m^2) are the
// exposed faces of a collar between two rods; the lengths of the front rods follow from the masses
// (11.2 kg and 0.3 kg, steel 7850 kg/m^3). The mesh's polygonal cross-sections (chords between the
// nodes of a circle) would lose a fraction 1 - sin(t)/t of every area and volume (t = the angle of one
// layer, 0.29 % at NT = 12): every radius is scaled by sqrt(t/sin t) so that the meshed annuli have
// exactly the circles' areas and the parts exactly the masses (the nodes sit outside the circle by
// that factor, their chords' midpoints inside).
//
// Positions: the rear shoulder of the piston's chamber (its inner end stop) is x = 0; at the start the
// piston is at x_p = 0.04 m (its collar's rear face at x = 0.04), so the system side's position is
// x_p = 0.04 + u_x; its outer end stop is at x_p = S_P. The valve likewise from x_v = 0.005 within
// [0, S_V]. Small gaps (GAP) keep the parts apart; the liners' outer faces sit GAP_TIE inside the
// housing's bores (the tied contacts bridge them).

DefineConstant[
  NT = {12, Name "Parameters/NT", Help "layers of the quarter revolution"},
  H = {0.0097, Name "Parameters/H", Help "axial element size of the swept parts [m]"},
  HR = {0.004, Name "Parameters/HR", Help "radial element size of the swept parts [m]"},
  HH = {0.0104, Name "Parameters/HH", Help "element size of the housing [m]"},
  TOOL = {0, Choices {0, 1}, Name "Parameters/TOOL", Help "mesh the tool (Case 2)"},
  HT = {0.0193, Name "Parameters/HT", Help "axial element size of the tool [m]"},
  HTR = {0.006, Name "Parameters/HTR", Help "radial element size of the tool [m]"},
  NTT = {8, Name "Parameters/NTT", Help "layers of the tool's quarter revolution"},
  NTV = {12, Name "Parameters/NTV", Help "layers of the valve's quarter revolution (Case 2: 6, for its time step)"},
  M_PISTON = {11.2, Name "Parameters/M_PISTON", Help "piston mass, full model [kg]"},
  M_VALVE = {0.3, Name "Parameters/M_VALVE", Help "valve mass, full model [kg]"},
  A_A = {6.7e-4, Name "Parameters/A_A", Help "piston area in cavity A [m^2]"},
  A_B = {1.96e-4, Name "Parameters/A_B", Help "piston area in cavity B [m^2]"},
  A_C = {1.98e-4, Name "Parameters/A_C", Help "valve area in cavity C [m^2]"},
  A_D = {2.39e-4, Name "Parameters/A_D", Help "valve area in cavity D [m^2]"},
  S_P = {0.0915, Name "Parameters/S_P", Help "piston stroke between its end stops [m]"},
  S_V = {0.01, Name "Parameters/S_V", Help "valve travel between its end stops [m]"},
  X_TOOL = {0.085, Name "Parameters/X_TOOL", Help "piston position x_p at which it touches the tool [m]"},
  L_TOOL = {0.5, Name "Parameters/L_TOOL", Help "tool length [m]"}
];

RHO = 7850;           // steel (Table 1)
X0P = 0.04;           // piston start position (paper)
X0V = 0.005;          // valve start position (paper)
GAP = 2e-4;           // radial gap between a sliding part and its liner [m]
GAP_TIE = 5e-5;       // gap between a liner and the housing's bore [m]
GAP_X = 1e-4;         // axial gap between the liners [m]

// Piston: bore RI_P, collar R_P, rear rod RR_P (A = pi (R^2 - RR^2)), front rod RF_P (B).
RI_P = 0.010; R_P = 0.035;
RR_P = Sqrt(R_P^2 - A_A/Pi);
RF_P = Sqrt(R_P^2 - A_B/Pi);
LR_P = 0.10; LC_P = 0.15;
LF_P = (M_PISTON/RHO/Pi - (RR_P^2 - RI_P^2)*LR_P - (R_P^2 - RI_P^2)*LC_P) / (RF_P^2 - RI_P^2);
// Valve: bore RI_V, collar R_V, rear rod RA_V (C), front rod RB_V (D).
RI_V = 0.004; R_V = 0.012;
RA_V = Sqrt(R_V^2 - A_C/Pi);
RB_V = Sqrt(R_V^2 - A_D/Pi);
LA_V = 0.05; LC_V = 0.04;
LB_V = (M_VALVE/RHO/Pi - (RA_V^2 - RI_V^2)*LA_V - (R_V^2 - RI_V^2)*LC_V) / (RB_V^2 - RI_V^2);
If (LF_P <= 0.02 || LB_V <= 0.01)
  Error("percussion.geo: the masses leave no front rod (LF_P = %g m, LB_V = %g m)", LF_P, LB_V);
  Abort;
EndIf

T = Pi/2/NT; KC = Sqrt(T/Sin(T));   // equal-area radius factor of the piston, valve, liners, housing
TT = Pi/2/NTT; KT = Sqrt(TT/Sin(TT)); // and of the tool
TV = Pi/2/NTV; KV = Sqrt(TV/Sin(TV)); // and of the valve

// Axial layout (x of the faces at the start).
XP_REAR = X0P - LR_P; XP_C1 = X0P + LC_P; XP_FRONT = XP_C1 + LF_P;
XL_B = LC_P + S_P;                   // the piston liner's front shoulder (outer stop)
XL_REAR = XP_REAR - X0P - 0.005;     // the rear guide holds the rear rod at x_p = 0 too
XL_FRONT = XL_B + 0.08;
XV_FRONT = XL_REAR - GAP_X - 0.002 - (S_V - X0V); // the valve's front rod end at the start
XV_C1 = XV_FRONT - LB_V; XV_C0 = XV_C1 - LC_V; XV_REAR = XV_C0 - LA_V;
XVL_D = XV_C1 + (S_V - X0V);         // the valve liner's front shoulder (stop at x_v = S_V)
XVL_C = XV_C0 - X0V;                 // its rear shoulder (stop at x_v = 0)
XVL_FRONT = XL_REAR - GAP_X;
XVL_REAR = XV_REAR - X0V - 0.005;
RLO_P = R_P + GAP + 0.008;           // liner outer radii
RLO_V = R_V + GAP + 0.006;
R_H = 0.075;                         // housing outer radius
XT_REAR = XP_FRONT + (X_TOOL - X0P); // the tool's rear face

// ---------------------------------------------------------------------------------------------
// Grid(): a profile of rectangles in the x-r plane (z = 0, r = y), revolved about x by 90 degrees.
// In: gx[] (x breaks), gr[] (r breaks), gnx[], gnr[] (divisions of each interval), gm[] (cell (i, j)
// solid: gm[i * (#gr - 1) + j]), gnt (layers); optionally gR[] (the radius of line j at x line i:
// gR[i * #gr + j], so that a line may slant across a cell; empty: gr[j] everywhere; Divisions()
// reads gr[]). Out: per cell c: gv[c] (volume), gfl[c], gfr[c] (the
// faces at x = gx[i] and gx[i+1]), gfi[c], gfo[c] (the cylinders at gr[j], gr[j+1]), gfz[c] (the face
// on z = 0), gfy[c] (on y = 0); -1 for an empty cell.
Function Grid
  NX = #gx[]; NR = #gr[]; NC = (NX - 1) * (NR - 1);
  For i In {0:NX-1}
    For j In {0:NR-1}
      rr = gr[j];
      If (#gR[] > 0)
        rr = gR[i*NR + j];
      EndIf
      gp[i*NR + j] = newp; Point(gp[i*NR + j]) = {gx[i], rr, 0, 1};
    EndFor
  EndFor
  For i In {0:NX-2}
    For j In {0:NR-1}
      glh[i*NR + j] = newl; Line(glh[i*NR + j]) = {gp[i*NR + j], gp[(i+1)*NR + j]};
      Transfinite Curve{glh[i*NR + j]} = gnx[i] + 1;
    EndFor
  EndFor
  For i In {0:NX-1}
    For j In {0:NR-2}
      glv[i*(NR-1) + j] = newl; Line(glv[i*(NR-1) + j]) = {gp[i*NR + j], gp[i*NR + j + 1]};
      Transfinite Curve{glv[i*(NR-1) + j]} = gnr[j] + 1;
    EndFor
  EndFor
  gs[] = {}; gv[] = {}; gfl[] = {}; gfr[] = {}; gfi[] = {}; gfo[] = {}; gfz[] = {}; gfy[] = {};
  For c In {0:NC-1}
    gv[c] = -1; gfl[c] = -1; gfr[c] = -1; gfi[c] = -1; gfo[c] = -1; gfz[c] = -1; gfy[c] = -1;
  EndFor
  For i In {0:NX-2}
    For j In {0:NR-2}
      c = i*(NR-1) + j;
      If (gm[c])
        cl = newll;
        Curve Loop(cl) = {glh[i*NR + j], glv[(i+1)*(NR-1) + j], -glh[i*NR + j + 1], -glv[i*(NR-1) + j]};
        s = news; Plane Surface(s) = {cl};
        Transfinite Surface{s}; Recombine Surface{s};
        gs[] += s; gfz[c] = s;
      EndIf
    EndFor
  EndFor
  gex[] = Extrude{{1, 0, 0}, {0, 0, 0}, Pi/2}{Surface{gs[]}; Layers{gnt}; Recombine;};
  k = 0;
  For c In {0:NC-1}
    If (gm[c])
      gfy[c] = gex[6*k]; gv[c] = gex[6*k + 1];
      gfi[c] = gex[6*k + 2]; gfr[c] = gex[6*k + 3]; gfo[c] = gex[6*k + 4]; gfl[c] = gex[6*k + 5];
      k += 1;
    EndIf
  EndFor
Return

// Divisions(): the divisions of each interval of gx[] at size gh and of gr[] at ghr, at least one.
Function Divisions
  For i In {0:#gx[]-2}
    n = Ceil((gx[i+1] - gx[i]) / gh - 1e-9);
    If (n < 1)
      n = 1;
    EndIf
    gnx[i] = n;
  EndFor
  For j In {0:#gr[]-2}
    n = Ceil((gr[j+1] - gr[j]) / ghr - 1e-9);
    If (n < 1)
      n = 1;
    EndIf
    gnr[j] = n;
  EndFor
Return

// Collect(): the volumes of the last Grid() in gvol[]; its faces on the symmetry planes added to
// symz[] and symy[]. (One statement per line: Gmsh 4.8 runs a For or If written on one line wrongly.)
Function Collect
  gvol[] = {};
  For c In {0:#gv[]-1}
    If (gv[c] >= 0)
      gvol[] += gv[c];
      symz[] += gfz[c];
      symy[] += gfy[c];
    EndIf
  EndFor
Return

symz[] = {}; symy[] = {}; gR[] = {};

// ---- the piston: r intervals [RI, RR] [RR, RF] [RF, R]; x: rear rod, collar, front rod -------------
gx[] = {XP_REAR, X0P, XP_C1, XP_FRONT};
gr[] = {KC*RI_P, KC*RR_P, KC*RF_P, KC*R_P};
gm[] = {1, 0, 0,   1, 1, 1,   1, 1, 0};
gh = H; ghr = HR; gnt = NT;
Call Divisions;
Call Grid;
Call Collect;
pistonV[] = gvol[];
pistonA[] = {gfl[4], gfl[5]};   // the collar's rear face over [RR, R]
pistonB[] = {gfr[5]};           // its front face over [RF, R]
pistonImpact[] = {gfr[6], gfr[7]}; // the front rod's end face
pistonRodA[] = {gfo[0]};        // the rear rod's cylinder (in cavity A where it has left the guide)
pistonRodB[] = {gfo[7]};        // the front rod's cylinder (in B until it enters the guide)

// ---- the piston liner: r [RR+g, RF+g] [RF+g, R+g] [R+g, RLO]; x: rear guide, chamber, front guide --
gx[] = {XL_REAR, 0, XL_B, XL_FRONT};
gr[] = {KC*(RR_P + GAP), KC*(RF_P + GAP), KC*(R_P + GAP), KC*RLO_P};
gm[] = {1, 1, 1,   0, 0, 1,   0, 1, 1};
Call Divisions;
Call Grid;
Call Collect;
linerV[] = gvol[];
linerA[] = {gfr[0], gfr[1]};    // the rear shoulder over [RR+g, R+g]: the inner end stop
linerB[] = {gfl[7]};            // the front shoulder over [RF+g, R+g]: the outer end stop
linerOuter[] = {gfo[2], gfo[5], gfo[8]};
linerBore[] = {gfi[5]};         // the chamber's bore: A behind the collar, B ahead of it

// ---- the valve: r [RI, Rm] [Rm, R], Rm = RA along the rear rod and RB along the front rod (the line
// slants across the collar: a separate line at RB would leave a ring of elements RA - RB = 0.76 mm
// thick, which would set the time step); x: rear rod, collar, front rod. Its own NTV layers (at
// NT = 12 the arcs at the 4 mm bore would be 0.5 mm).
gx[] = {XV_REAR, XV_C0, XV_C1, XV_FRONT};
gr[] = {KV*RI_V, KV*RA_V, KV*R_V};
gR[] = {KV*RI_V, KV*RA_V, KV*R_V,   KV*RI_V, KV*RA_V, KV*R_V,
        KV*RI_V, KV*RB_V, KV*R_V,   KV*RI_V, KV*RB_V, KV*R_V};
gm[] = {1, 0,   1, 1,   1, 0};
gnt = NTV;
Call Divisions;
Call Grid;
Call Collect;
valveV[] = gvol[];
valveC[] = {gfl[3]};            // the collar's rear face over [RA, R]
valveD[] = {gfr[3]};            // its front face over [RB, R]
valveRodC[] = {gfo[0]};         // the rear rod's cylinder
valveRodD[] = {gfo[4]};         // the front rod's cylinder
gR[] = {};
gnt = NT;

// ---- the valve liner: r [RB+g, Rm] [Rm, R+g] [R+g, RLO], Rm = RA+g at the rear guide (its bore) and
// halfway between RB+g and R+g at the front guide (which holds the front rod: no ring RA - RB thick
// there); x: rear guide, chamber, front guide ------------------------------------------------------
gx[] = {XVL_REAR, XVL_C, XVL_D, XVL_FRONT};
gr[] = {KC*(RB_V + GAP), KC*(RA_V + GAP), KC*(R_V + GAP), KC*RLO_V};
RM_VL = (RB_V + R_V)/2 + GAP;
gR[] = {KC*(RB_V + GAP), KC*(RA_V + GAP), KC*(R_V + GAP), KC*RLO_V,
        KC*(RB_V + GAP), KC*(RA_V + GAP), KC*(R_V + GAP), KC*RLO_V,
        KC*(RB_V + GAP), KC*RM_VL, KC*(R_V + GAP), KC*RLO_V,
        KC*(RB_V + GAP), KC*RM_VL, KC*(R_V + GAP), KC*RLO_V};
gm[] = {0, 1, 1,   0, 0, 1,   1, 1, 1};
Call Divisions;
Call Grid;
Call Collect;
vlinerV[] = gvol[];
vlinerC[] = {gfr[1]};           // the rear shoulder over [RA+g, R+g]: the stop at x_v = 0
vlinerD[] = {gfl[6], gfl[7]};   // the front shoulder over [RB+g, R+g]: the stop at x_v = S_V
vlinerOuter[] = {gfo[2], gfo[5], gfo[8]};
vlinerBore[] = {gfi[5]};        // the chamber's bore: C behind the collar, D ahead of it
gR[] = {};

// ---- the housing: around both liners, revolved without layers: tetrahedra -------------------------
XH_STEP = XVL_FRONT + GAP_X/2;
hp[] = {};
hp[] += newp; Point(hp[0]) = {XVL_REAR, KC*(RLO_V + GAP_TIE), 0, HH};
hp[] += newp; Point(hp[1]) = {XH_STEP, KC*(RLO_V + GAP_TIE), 0, HH};
hp[] += newp; Point(hp[2]) = {XH_STEP, KC*(RLO_P + GAP_TIE), 0, HH};
hp[] += newp; Point(hp[3]) = {XL_FRONT, KC*(RLO_P + GAP_TIE), 0, HH};
hp[] += newp; Point(hp[4]) = {XL_FRONT, KC*R_H, 0, HH};
hp[] += newp; Point(hp[5]) = {XVL_REAR, KC*R_H, 0, HH};
hl[] = {};
For k In {0:5}
  hl[] += newl; Line(hl[k]) = {hp[k], hp[(k+1)%6]};
EndFor
hcl = newll; Curve Loop(hcl) = {hl[]};
hs = news; Plane Surface(hs) = {hcl};
hex[] = Extrude{{1, 0, 0}, {0, 0, 0}, Pi/2}{Surface{hs};};
// hex[]: the face on y = 0, the volume, then one face per line of the loop
housingV = hex[1];
symz[] += hs; symy[] += hex[0];
housingBoreV[] = {hex[2]};      // around the valve liner
housingBoreP[] = {hex[4]};      // around the piston liner
housingOuter[] = {hex[6]};      // the outer cylinder: the housing's mounting

// ---- the tool (Case 2): a straight tube on the axis, hit by the piston's front rod at x_p = X_TOOL --
If (TOOL)
  gx[] = {XT_REAR, XT_REAR + L_TOOL};
  gr[] = {KT*RI_P, KT*RF_P};
  gm[] = {1};
  gh = HT; ghr = HTR; gnt = NTT;
  Call Divisions;
  Call Grid;
  toolV = gv[0]; symz[] += gfz[0]; symy[] += gfy[0];
  toolImpact[] = {gfl[0]};
  toolEnd[] = {gfr[0]};
EndIf

// ---- physical groups: the parts, the cavities' wetted faces, the stops, the ties, the planes ------
Physical Volume("piston", 1) = {pistonV[]};
Physical Volume("valve", 2) = {valveV[]};
Physical Volume("piston_liner", 3) = {linerV[]};
Physical Volume("valve_liner", 4) = {vlinerV[]};
Physical Volume("housing", 5) = {housingV};
Physical Surface("cavity_A", 11) = {pistonA[]};
Physical Surface("cavity_B", 12) = {pistonB[]};
Physical Surface("cavity_C", 13) = {valveC[]};
Physical Surface("cavity_D", 14) = {valveD[]};
// Every wetted wall of each cavity (Case 2 loads the elastic liners and rods with the pressure
// too): the collar face, the liner's shoulder, the chamber's bore and the rod's cylinder. Which
// of the bore's and the rod's faces are in the cavity changes as the part moves: the
// co-simulation's region control (cosim.k) switches them.
Physical Surface("cavity_A_walls", 15) = {pistonA[], linerA[], linerBore[], pistonRodA[]};
Physical Surface("cavity_B_walls", 16) = {pistonB[], linerB[], linerBore[], pistonRodB[]};
Physical Surface("cavity_C_walls", 17) = {valveC[], vlinerC[], vlinerBore[], valveRodC[]};
Physical Surface("cavity_D_walls", 18) = {valveD[], vlinerD[], vlinerBore[], valveRodD[]};
Physical Surface("stop_A_liner", 21) = {linerA[]};
Physical Surface("stop_B_liner", 22) = {linerB[]};
Physical Surface("stop_C_liner", 23) = {vlinerC[]};
Physical Surface("stop_D_liner", 24) = {vlinerD[]};
Physical Surface("piston_liner_outer", 31) = {linerOuter[]};
Physical Surface("valve_liner_outer", 32) = {vlinerOuter[]};
Physical Surface("housing_bore_piston", 33) = {housingBoreP[]};
Physical Surface("housing_bore_valve", 34) = {housingBoreV[]};
Physical Surface("housing_outer", 35) = {housingOuter[]};
Physical Surface("piston_impact", 41) = {pistonImpact[]};
If (TOOL)
  Physical Volume("tool", 6) = {toolV};
  Physical Surface("tool_impact", 42) = {toolImpact[]};
  Physical Surface("tool_end", 43) = {toolEnd[]};
EndIf
Physical Surface("symmetry_z0", 51) = {symz[]};
Physical Surface("symmetry_y0", 52) = {symy[]};
