<!-- Spin-up manoeuvre of Simo & Vu-Quoc (1986): a flexible beam clamped to a rigid hub
     whose rotation is prescribed, phi(t) = (w/T)(t^2/2 + (T/2pi)^2 (cos(2pi t/T) - 1))
     for t < T and w (t - T/2) after; w = 6 rad/s, T = 15 s. The geometrically exact beam
     stays close to the rotating frame (a linearized model would diverge); the tip
     deflection in the hub frame is sensor tip.y. -->
<scene name="spin_up">
  <parameter name="w" value="6"/>
  <parameter name="T" value="15"/>
  <parameter name="L" value="10"/>
  <parameter name="n" value="20"/>
  <parameter name="dt" value="5e-3"/>
  <parameter name="tEnd" value="30"/>
  <rigidBody name="hub" m="100" J="10" shape="circle" radius="0.3"/>
  <prescribe name="hub_x" body="hub" coordinate="x" value="0"/>
  <prescribe name="hub_y" body="hub" coordinate="y" value="0"/>
  <prescribe name="hub_rotation" body="hub" coordinate="phi"
             value="t &lt; T ? w/T*(t^2/2 + (T/(2*pi))^2*(cos(2*pi*t/T) - 1)) : w*(t - T/2)"
             velocity="t &lt; T ? w/T*(t - T/(2*pi)*sin(2*pi*t/T)) : w"
             acceleration="t &lt; T ? w/T*(1 - cos(2*pi*t/T)) : 0"/>
  <beam name="beam" start="0 0" end="L 0" elements="n" EA="2.8e7" GA="1e7" EI="1.4e4" rhoA="1.2" rhoI="6e-4"/>
  <joint name="clamp" type="rigid" body1="hub" beam2="beam" xi2="0"/>
  <sensor name="tip" beam="beam" xi="L" fields="x y" frame="hub"/>
  <sensor name="hub" body="hub" fields="phi omega"/>
  <sensor name="root" constraint="clamp"/>
  <!-- The rigid clamp to the driven hub is an index-3 constraint: generalized-alpha. -->
  <dynamic integrator="generalizedAlpha" rhoInf="0.9" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.25"/>
</scene>
