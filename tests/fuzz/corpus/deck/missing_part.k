*KEYWORD
*TITLE
bad input: missing_part.k
$ element 3 is in part 7, which does not exist
*CONTROL_TERMINATION
     1e-05
*PART
bar
         1         1         1
*SECTION_SOLID
         1         1
*MAT_ELASTIC
         1      7850   2.1e+11       0.3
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
*ELEMENT_SOLID
       1       1       1       2       3       4       5       6       7       8
       2       1       5       6       7       8       9      10      11      12
       3       7       9      10      11      12      13      14      15      16
*END
