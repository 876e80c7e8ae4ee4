*KEYWORD
*TITLE
bar for fe check
$ Part 1: steel (rho 7850, E 2.1e11, nu 0.3), four 10 x 10 mm hexahedra along x, three
$ 10 mm long and element 4 5 mm long. Dilatational speed c = sqrt(E (1 - nu) /
$ ((1 + nu)(1 - 2 nu) rho)) = sqrt(2.1e11 * 0.7 / (1.3 * 0.4 * 7850)) = 6000.98 m/s.
$ Element 4: L = V / A_max = (10 * 10 * 5 mm^3) / (10 * 10 mm^2) = 5 mm, L/c =
$ 0.005 / 6000.98 = 8.33197e-7 s; elements 1-3: 1.66639e-6 s. TSSFAC 0.9: the first
$ step is 7.49877e-7 s. Part 2: a rigid 20 mm cube (does not limit the step).
$ Mass: part 1 3.5e-6 m^3 x 7850 = 0.027475 kg, part 2 8e-6 m^3 x 7850 = 0.0628 kg,
$ total 0.090275 kg; centre x = (0.027475 * 0.0175 - 0.0628 * 0.02) / 0.090275
$ = -0.00858696 m. Element 4's aspect ratio: 10 / 5 = 2.
*CONTROL_TERMINATION
     1e-05
*CONTROL_TIMESTEP
         0       0.9
*PART
bar
         1         1         1
*PART
anvil
         2         1         2
*SECTION_SOLID
         1         1
*MAT_ELASTIC
         1      7850   2.1e+11       0.3
*MAT_RIGID
         2      7850   2.1e+11       0.3
         0         0         0
         0
*NODE
       1               0               0               0       0       0
       2               0            0.01               0       0       0
       3               0            0.01            0.01       0       0
       4               0               0            0.01       0       0
       5            0.01               0               0       0       0
       6            0.01            0.01               0       0       0
       7            0.01            0.01            0.01       0       0
       8            0.01               0            0.01       0       0
       9            0.02               0               0       0       0
      10            0.02            0.01               0       0       0
      11            0.02            0.01            0.01       0       0
      12            0.02               0            0.01       0       0
      13            0.03               0               0       0       0
      14            0.03            0.01               0       0       0
      15            0.03            0.01            0.01       0       0
      16            0.03               0            0.01       0       0
      17           0.035               0               0       0       0
      18           0.035            0.01               0       0       0
      19           0.035            0.01            0.01       0       0
      20           0.035               0            0.01       0       0
     101           -0.03               0               0       0       0
     102           -0.01               0               0       0       0
     103           -0.01            0.02               0       0       0
     104           -0.03            0.02               0       0       0
     105           -0.03               0            0.02       0       0
     106           -0.01               0            0.02       0       0
     107           -0.01            0.02            0.02       0       0
     108           -0.03            0.02            0.02       0       0
*ELEMENT_SOLID
       1       1       1       2       3       4       5       6       7       8
       2       1       5       6       7       8       9      10      11      12
       3       1       9      10      11      12      13      14      15      16
       4       1      13      14      15      16      17      18      19      20
       9       2     101     102     103     104     105     106     107     108
*END
