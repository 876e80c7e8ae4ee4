*KEYWORD
*TITLE
percussion unit, Case 1: the piston and the control valve as rigid bodies
$ Andersson et al. (SICFP'17), Case 1: the quarter model of ../mesh/percussion.geo (meshed by
$ `koppla fe mesh ../mesh/percussion.geo -o ../mesh/case1.k`), every part rigid: the piston and the
$ valve move along x only (CON1 = 5: y and z fixed, CON2 = 7: no rotation), the liners and the
$ housing are fixed (CON1 = CON2 = 7). The four cavities' pressures and the two parts' motions are
$ coupled to the system model (system.hmf) through cosim.k. The end stops are surface-to-surface
$ contacts between the collars and the liners' shoulders with 60 % of critical viscous damping
$ (the paper): the piston's at x_p = 0 and 0.0915 m, the valve's at x_v = 0 and 0.01 m.
$ Units: SI (m, kg, s, N, Pa).
*INCLUDE
../mesh/case1.k
*CONTROL_TERMINATION
$   endtim
       0.3
*CONTROL_TIMESTEP
$   dtinit    tssfac
       0.0       0.9
$ Fully integrated solids (ELFORM 2, as the paper); rigid parts have no internal forces.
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
         5         2
$ Steel (Table 1): rho 7850 kg/m^3, E 210 GPa, nu 0.3 (E sets the contact stiffness).
*MAT_RIGID_TITLE
piston
$      mid        ro         e        pr         n    couple         m     alias
         1    7850.0    2.1e11       0.3
$      cmo      con1      con2
       1.0         5         7
*MAT_RIGID_TITLE
valve
         2    7850.0    2.1e11       0.3
       1.0         5         7
*MAT_RIGID_TITLE
piston liner
         3    7850.0    2.1e11       0.3
       1.0         7         7
*MAT_RIGID_TITLE
valve liner
         4    7850.0    2.1e11       0.3
       1.0         7         7
*MAT_RIGID_TITLE
housing
         5    7850.0    2.1e11       0.3
       1.0         7         7
$ The end stops: the collars' faces (the cavities' segment sets) against the liners' shoulders.
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID
$      cid                                                                   heading
         1piston inner stop
$    surfa     surfb  surfatyp  surfbtyp
        11        21         0         0
$       fs        fd        dc        vc       vdc
       0.0       0.0       0.0       0.0      60.0
$     sfsa      sfsb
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
*DATABASE_GLSTAT
$       dt
    1.0e-4
*END
