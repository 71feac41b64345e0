<!-- Cantilever under a dead vertical tip load P = k EI/L² (the classical elastica
     benchmark; PL²/EI = k). L = 1, EI = 1, EA = GA = 1e4. Reference: tests/integration/
     test_cantilever.cpp solves the extensible, shearable Reissner elastica by shooting. -->
<scene name="cantilever_tip_load">
  <parameter name="k" value="1"/>
  <parameter name="n" value="32"/>
  <parameter name="L" value="1"/>
  <parameter name="EI" value="1"/>
  <parameter name="steps" value="max(4, 2*k)"/>
  <beam name="beam" start="0 0" end="L 0" elements="n" EA="1e4" GA="1e4" EI="EI" rhoA="1" rhoI="1e-3"/>
  <fix name="clamp" beam="beam" xi="0" coordinates="u1 u2 theta"/>
  <pointLoad name="P" beam="beam" xi="L" F2="-k*EI/L^2"/>
  <sensor name="tip" beam="beam" xi="L" fields="u1 u2 theta"/>
  <sensor name="root" constraint="clamp"/>
  <static loadSteps="steps"/>
</scene>
