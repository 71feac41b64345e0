<!-- Axial rod of docs/theory.md §T-11.1 (paper §4.2) with the sliding-beam formulation:
     three variable domains of xi-lengths 1, 0.5, 0.5 m (n/2, n/4, n/4 elements). The
     outer boundaries are the material ends; the interior ones are spatially fixed
     sections at x = 1 m and x = 1.5 m, so the material slides through those nodes.
     Same loads as axial_rod_gebt.xml. Sensors x1, x2: displacement and material
     point X currently at the sections. -->
<scene name="axial_rod_sbf">
  <parameter name="n" value="8"/>
  <parameter name="dt" value="1e-3"/>
  <parameter name="tEnd" value="2"/>
  <slidingBeam name="rod" EA="100" GA="100" EI="1" rhoA="2" rhoI="1e-3">
    <domain name="d1" length="1" elements="n/2"/>
    <domain name="d2" length="0.5" elements="n/4"/>
    <domain name="d3" length="0.5" elements="n/4"/>
  </slidingBeam>
  <section name="s1" beam="rod" at="d1.end" x="1"/>
  <section name="s2" beam="rod" at="d2.end" x="1.5"/>
  <fix name="root" beam="rod" xi="0" coordinates="u1"/>
  <fix name="axial" beam="rod" allNodes="1" coordinates="u2 theta"/>
  <distributedLoad name="f" beam="rod" f1="10"/>
  <pointLoad name="F" beam="rod" xi="2" F1="-5"/>
  <sensor name="tip" beam="rod" xi="2" fields="u1"/>
  <sensor name="x1" beam="rod" xi="1" fields="u1 X"/>
  <sensor name="x2" beam="rod" xi="1.5" fields="u1 X"/>
  <sensor name="energy" energy="1"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.1"/>
</scene>
