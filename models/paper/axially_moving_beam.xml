<!-- Axially moving beam with a lifted support (docs/theory.md §T-11.3, paper §4.4 after
     Vetyukov 2018). Supports at x = 0 and x = D = 1 m; material pre-strained by
     eps0 = 0.1 is supplied at v0 (reference length per second) through both supports;
     the right support is lifted by h(t) = h0 (1 - cos(pi t/T))/2 during T, then held.
     Two domains split at a spatially fixed mid-span section (x = D/2). -->
<scene name="axially_moving_beam">
  <parameter name="v0" value="0.1"/>
  <parameter name="T" value="1"/>
  <parameter name="n1" value="64"/>
  <parameter name="n2" value="64"/>
  <parameter name="h0" value="0.4"/>
  <parameter name="D" value="1"/>
  <parameter name="eps0" value="0.1"/>
  <parameter name="L" value="D/(1+eps0)"/>
  <parameter name="dt" value="1e-3"/>
  <parameter name="tEnd" value="5"/>
  <slidingBeam name="beam" EA="1" GA="5/6*1/2" EI="0.05^2/12" rhoA="1" rhoI="0.05^2/12" endX0="L">
    <domain name="left" length="D/2" elements="n1" X0="0"/>
    <domain name="right" length="L - D/2" elements="n2" X0="L/2"/>
  </slidingBeam>
  <initial beam="beam" domain="left" u1="(1 - L/D)*xi" u1dot="v0"/>
  <initial beam="beam" domain="right" u1="(D - L)*(D - L - xi)/(D - 2*L)" u1dot="v0"/>
  <movingSupport name="left_support" beam="beam" at="left.start" point="0 0"
                 axial="1" transverse="1" rotation="1" supplyRate="v0"/>
  <movingSupport name="right_support" beam="beam" at="right.end" point="D 0"
                 y="t &lt; T ? 0.5*h0*(1 - cos(pi*t/T)) : h0"
                 axial="1" transverse="1" rotation="1" supplyRate="v0"/>
  <section name="mid_section" beam="beam" at="left.end" x="D/2"/>
  <sensor name="mid" beam="beam" xi="D/2" fields="u1 u2 X"/>
  <sensor name="lift" constraint="right_support"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.5"/>
</scene>
