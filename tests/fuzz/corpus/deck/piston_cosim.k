*KEYWORD
$ The rigid piston of piston.k coupled to piston_cosim.hmf (tests/integration/CosimPistonTest.cpp):
$ chamber A on its rear face, chamber B on the quarter front face, the piston's motion to a spring.
*COSIM_CONNECTION
$ HOST                                      PORT   TIMEOUT
127.0.0.1                                      0      10.0
*COSIM_HYDRAULIC_PORT
$ NAME              SSID       SYM        P0
A                        1       1.0     2.5e4
*COSIM_HYDRAULIC_PORT
B                        2       1.0     1.0e5
*COSIM_MECHANICAL_PORT
$ NAME               PID      NSID       SYM        X0
Piston                   1                 1.0       0.0
*COSIM_CONTROL
$ DT         START      STOP    SCHEME    HISTDT
1.0e-5         0.0      0.02     EXACT
*END
