<!-- A nearly string-like tensioned span travelling through two supports: small
     transverse vibrations against the classical travelling-string frequencies
     omega_n = (n pi/D)(c^2 - v^2)/c, c^2 = N/mu, mu = rhoA/(1+eps0) per current length,
     v = (1+eps0) v0 the physical transport speed (v0 is material reference length per
     second). Tension N = EA eps0 = 10 N gives c = 3.317 m/s. EI is tiny; rhoI keeps the
     rotary wave speed sqrt(EI/rhoI) = 10 m/s above every transport speed studied (a
     Timoshenko beam moving faster than one of its wave speeds is unstable).
     The mid node is a spatially fixed section where the frequency is measured. -->
<scene name="travelling_string">
  <parameter name="v0" value="1.0"/>
  <parameter name="n" value="32"/>
  <parameter name="D" value="1"/>
  <parameter name="eps0" value="0.1"/>
  <parameter name="L" value="D/(1+eps0)"/>
  <parameter name="A" value="1e-3"/>
  <parameter name="dt" value="1e-3"/>
  <parameter name="tEnd" value="4"/>
  <slidingBeam name="beam" EA="100" GA="100" EI="1e-6" rhoA="1" rhoI="1e-8" endX0="L">
    <domain name="left" length="D/2" elements="n" X0="0"/>
    <domain name="right" length="D/2" elements="n" X0="L/2"/>
  </slidingBeam>
  <!-- Uniform pre-strain (positions x = xi), a small sine with matching section rotation
       (no initial shear), and the transport rate. -->
  <initial beam="beam" u1="(1 - L/D)*xi" u2="A*sin(pi*xi/D)" theta="A*pi/D*cos(pi*xi/D)" u1dot="v0"/>
  <movingSupport name="left_support" beam="beam" at="left.start" point="0 0" axial="1" transverse="1" supplyRate="v0"/>
  <movingSupport name="right_support" beam="beam" at="right.end" point="D 0" axial="1" transverse="1" supplyRate="v0"/>
  <section name="mid_section" beam="beam" at="left.end" x="D/2"/>
  <sensor name="mid" beam="beam" xi="D/2" fields="u2"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.5"/>
</scene>
