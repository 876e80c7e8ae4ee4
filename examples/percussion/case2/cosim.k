*KEYWORD
$ Case 2's co-simulation configuration (docs/theory/cosim.md section 2): the four cavities of the
$ reference model and the two moving parts, full-model values (the FE model is a quarter: SYM 4).
$ `koppla cosim fmu cosim.k -o percussion_case2.fmu` generates the FMU system.hmf names;
$ `koppla cosim run .` does that and runs both sides.
*COSIM_CONNECTION
$ HOST                                      PORT   TIMEOUT
127.0.0.1                                      0      30.0
$ The cavities: every wetted wall (segment sets 15-18 of ../mesh/case2.k: the collar face, the
$ liner's shoulder, the chamber's bore and the rod's cylinder), so that the pressure loads the
$ elastic liners and rods too; P0 = the cavities' start pressure (the reference model's 1e5 Pa).
$ Card 2 is the cavity's extent along x, card 3 the ports whose displacement moves its ends: A
$ runs from the liner's rear shoulder (x = 0) to the piston collar's rear face (x = 0.04 at the
$ start), B from its front face (0.19) to the front shoulder (0.2415); C and D likewise for the
$ valve. A bore or rod face whose centre is outside gets no pressure and adds no flow (1 mm margins:
$ the faces' own segments stay inside while the piston's impact face, the Piston port, lags the
$ collar during an impact).
*COSIM_HYDRAULIC_PORT
$ NAME              SSID       SYM        P0
A                       15       4.0     1.0e5
$       AX        AY        AZ       MIN       MAX
       1.0       0.0       0.0    -0.001     0.041
$ MINP                MAXP
                    Piston
*COSIM_HYDRAULIC_PORT
B                       16       4.0     1.0e5
       1.0       0.0       0.0     0.189    0.2425
Piston
*COSIM_HYDRAULIC_PORT
C                       17       4.0     1.0e5
       1.0       0.0       0.0  -0.23121  -0.22421
                    Valve
*COSIM_HYDRAULIC_PORT
D                       18       4.0     1.0e5
       1.0       0.0       0.0  -0.18621  -0.17921
Valve
$ The moving parts: X0 = their start positions (the paper: x = 0.04 m and 0.005 m); B = the
$ reference cylinders' viscous friction B_p (B_piston 20, B_valve 10 N s/m). The elastic piston's
$ position is the mean over its impact face (node set 41, as the paper); the valve's over its part.
*COSIM_MECHANICAL_PORT
$ NAME               PID      NSID       SYM        X0        F0
Piston                            41       4.0      0.04       0.0
$       AX        AY        AZ         B
       1.0       0.0       0.0      20.0
*COSIM_MECHANICAL_PORT
Valve                    2                 4.0     0.005       0.0
       1.0       0.0       0.0      10.0
*COSIM_CONTROL
$ DT         START      STOP    SCHEME    HISTDT
1.0e-6         0.0       0.3     EXACT    1.0e-5
*END
