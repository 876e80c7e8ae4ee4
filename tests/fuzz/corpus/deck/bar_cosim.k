*KEYWORD
$ The elastic bar of bar.k on the end of the TLM line of bar_cosim.hmf (src/cosim/tests/CosimBarTest.cpp)
*COSIM_HYDRAULIC_PORT
$ NAME              SSID       SYM        P0
Bar                      1       1.0       0.0
*COSIM_CONTROL
$ DT         START      STOP    SCHEME    HISTDT
2.0e-6         0.0   1.36e-3     EXACT
*END
