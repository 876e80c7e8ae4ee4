*KEYWORD
$ The two rigid pistons of two_pistons.k coupled to two_pistons_cosim.hmf: four cavities and two
$ moving parts in one FMU (src/cosim/tests/CosimTwoPistonsTest.cpp).
*COSIM_HYDRAULIC_PORT
A1,1,1.0,2.5e4
*COSIM_HYDRAULIC_PORT
B1,2,1.0
*COSIM_HYDRAULIC_PORT
A2,3,1.0,2.5e4
*COSIM_HYDRAULIC_PORT
B2,4,1.0
*COSIM_MECHANICAL_PORT
P1,1,,1.0,0.0
*COSIM_MECHANICAL_PORT
P2,2,,1.0,0.0
*COSIM_CONTROL
1.0e-5,0.0,0.02,EXACT
*END
