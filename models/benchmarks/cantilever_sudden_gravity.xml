<!-- Benchmark of issue 15: a 600-element cantilever under gravity applied suddenly at
     t = 0 (a body load of -1 N per kg on every element), geometrically nonlinear
     (the static deflection q L^4/(8 EI) = 2.3 m of L = 5 m is far beyond the linear
     range). Generalized-alpha with rhoInf = 1 (no numerical damping), h = 5e-4,
     8000 steps, modified Newton. Units: N, m, kg, s. Reference:
     tests/integration/test_cantilever.cpp checks the energy balance and the time
     convergence; docs/performance.md times it. -->
<scene name="cantilever_sudden_gravity">
  <parameter name="n" value="600"/>
  <parameter name="dt" value="5e-4"/>
  <parameter name="tEnd" value="4"/>
  <parameter name="g" value="1"/>
  <beam name="beam" start="0 0" end="5 0" elements="n" EA="2e6" GA="8.333e5" EI="6.667e3" rhoA="200" rhoI="0.6667"/>
  <fix name="clamp" beam="beam" xi="0" coordinates="u1 u2 theta"/>
  <gravity g="0 -g"/>
  <sensor name="tip" beam="beam" xi="5" fields="u1 u2 theta"/>
  <sensor name="root" constraint="clamp"/>
  <sensor name="energy" energy="1"/>
  <dynamic integrator="generalizedAlpha" rhoInf="1" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.1"/>
</scene>
