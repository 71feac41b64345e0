<!-- Axial rod of docs/theory.md §T-11.1 (paper §4.2) with conventional BeamGE2D elements:
     L = 2 m, EA = 100 N, rhoA = 2 kg/m; a uniform load f1 = 10 N/m and a tip force
     F1 = -5 N applied suddenly at t = 0 to the rod at rest; left end fixed, transverse
     displacement and rotation held at zero. Reference: the exact modal solution
     (tests/integration/test_axial_rod.cpp). -->
<scene name="axial_rod_gebt">
  <parameter name="n" value="8"/>
  <parameter name="L" value="2"/>
  <parameter name="dt" value="1e-3"/>
  <parameter name="tEnd" value="2"/>
  <beam name="rod" start="0 0" end="L 0" elements="n" EA="100" GA="100" EI="1" rhoA="2" rhoI="1e-3"/>
  <fix name="root" beam="rod" xi="0" coordinates="u1"/>
  <fix name="axial" beam="rod" allNodes="1" coordinates="u2 theta"/>
  <distributedLoad name="f" beam="rod" f1="10"/>
  <pointLoad name="F" beam="rod" xi="L" F1="-5"/>
  <sensor name="tip" beam="rod" xi="L" fields="u1"/>
  <sensor name="energy" energy="1"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.1"/>
</scene>
