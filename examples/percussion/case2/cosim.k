*KEYWORD
$ Case 2's co-simulation configuration (docs/theory/cosim.md section 2): the four cavities of the
$ reference model and the two moving parts, full-model values (the FE model is a quarter: SYM 4).
$ `koppla cosim fmu cosim.k -o percussion_case2.fmu` generates the FMU system.hmf names;
$ `koppla cosim run .` does that and runs both sides.
*COSIM_CONNECTION
$ HOST                                      PORT   TIMEOUT
127.0.0.1                                      0      30.0
$ The cavities: the collars' faces (segment sets 11-14 of ../mesh/case1.k); P0 = the cavities'
$ start pressure (the reference model's 1e5 Pa).
*COSIM_HYDRAULIC_PORT
$ NAME              SSID       SYM        P0
A                       11       4.0     1.0e5
*COSIM_HYDRAULIC_PORT
B                       12       4.0     1.0e5
*COSIM_HYDRAULIC_PORT
C                       13       4.0     1.0e5
*COSIM_HYDRAULIC_PORT
D                       14       4.0     1.0e5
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
