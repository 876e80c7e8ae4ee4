*KEYWORD
*TITLE
percussion unit, Case 2: elastic parts and a tool
$ Andersson et al. (SICFP'17), Case 2: the quarter model of ../mesh/percussion.geo with the tool
$ (`koppla fe mesh ../mesh/percussion.geo --set TOOL=1 -o ../mesh/case2.k`), elastic steel
$ everywhere. The liners are tied to the housing's bores, the housing is held on its outer
$ cylinder, the tool's far end is fixed; the symmetry planes z = 0 and y = 0 are SPCs. The end stops
$ are Case 1's contacts; the piston's front face hits the tool at x_p = 0.085 m through a contact
$ with 60 % of critical viscous damping (the paper). Structural damping: 0.75 % of critical over
$ 100 Hz - 20 kHz (a loss factor of 1.5 %, the paper). Units: SI.
*INCLUDE
../mesh/case2.k
*CONTROL_TERMINATION
$   endtim
       0.3
*CONTROL_TIMESTEP
$   dtinit    tssfac
       0.0       0.9
$ Fully integrated hexahedra (ELFORM 2, as the paper); the housing's tetrahedra ELFORM 10.
*SECTION_SOLID
$    secid    elform
         1         2
*SECTION_SOLID
         2         2
*SECTION_SOLID
         3         2
*SECTION_SOLID
         4         2
*SECTION_SOLID
         5        10
*SECTION_SOLID
         6         2
$ Steel (Table 1): rho 7850 kg/m^3, E 210 GPa, nu 0.3.
*MAT_ELASTIC_TITLE
piston
$      mid        ro         e        pr
         1    7850.0    2.1e11       0.3
*MAT_ELASTIC_TITLE
valve
         2    7850.0    2.1e11       0.3
*MAT_ELASTIC_TITLE
piston liner
         3    7850.0    2.1e11       0.3
*MAT_ELASTIC_TITLE
valve liner
         4    7850.0    2.1e11       0.3
*MAT_ELASTIC_TITLE
housing
         5    7850.0    2.1e11       0.3
*MAT_ELASTIC_TITLE
tool
         6    7850.0    2.1e11       0.3
$ Symmetry planes (segment sets 51, 52 are also node sets), the housing's mounting, the tool's end.
*BOUNDARY_SPC_SET
$     nsid       cid      dofx      dofy      dofz
        51         0         0         0         1
*BOUNDARY_SPC_SET
        52         0         0         1         0
*BOUNDARY_SPC_SET
        35         0         1         1         1
*BOUNDARY_SPC_SET
        43         0         1         1         1
$ The liners in the housing's bores.
*CONTACT_TIED_SURFACE_TO_SURFACE_ID
$      cid                                                                   heading
        11piston liner in the housing
$    surfa     surfb  surfatyp  surfbtyp
        31        33         0         0
*CONTACT_TIED_SURFACE_TO_SURFACE_ID
        12valve liner in the housing
        32        34         0         0
$ The end stops (as Case 1) and the impact on the tool.
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID
         1piston inner stop
        11        21         0         0
       0.0       0.0       0.0       0.0      60.0
      10.0      10.0
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID
         2piston outer stop
        12        22         0         0
       0.0       0.0       0.0       0.0      60.0
      10.0      10.0
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID
         3valve stop x_v = 0
        13        23         0         0
       0.0       0.0       0.0       0.0      60.0
      10.0      10.0
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID
         4valve stop x_v = 0.01
        14        24         0         0
       0.0       0.0       0.0       0.0      60.0
      10.0      10.0
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID
         5piston on the tool
        41        42         0         0
       0.0       0.0       0.0       0.0      60.0
      10.0      10.0
*DAMPING_FREQUENCY_RANGE
$    cdamp      flow     fhigh
    0.0075     100.0   20000.0
$ Output. glstat every 10 us: each output time also updates every element's largest von Mises
$ stress (summary.json's von_mises_max, and the VTU field von_mises_max: the paper's Figure 11b).
*DATABASE_GLSTAT
$       dt
    1.0e-5
$ The fields (VTU/PVD) every 10 ms, and every 20 us from 27.8 to 29.2 ms around the first impact
$ (the reference's piston passes x_p = 0.085 m at 28.3 ms): LCDT 100 gives the interval.
*DATABASE_BINARY_D3PLOT
$       dt      lcdt
       0.0       100
*DEFINE_CURVE_TITLE
d3plot interval
$     lcid
       100
$                  t                 dt
                 0.0               0.01
              0.0199               0.01
                0.02             0.0078
              0.0201              2.0e-5
              0.0292              2.0e-5
             0.02921               0.01
$ Stress histories (elout.csv) every 10 us of elements in one layer next to z = 0: the piston
$ liner along its chamber (at the rear shoulder, the bore, the front shoulder; the paper's
$ Figure 12 is an element of this liner), the piston at its impact face and at its collar, the
$ tool near its impact face and in its middle.
*DATABASE_ELOUT
$       dt
    1.0e-5
*DATABASE_HISTORY_SOLID
$     id1       id2       id3       id4       id5       id6       id7       id8
     11005     11137     11509     11521     11545     11557     11581     11689
     11797     11905     12013     12121     12229     12409     12445     12553
     12565     10597      9277     23846     24326
*END
