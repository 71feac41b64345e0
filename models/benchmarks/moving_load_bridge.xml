<!-- A simply supported beam (pinned at both ends, axially free at the right) crossed at
     constant speed v by a dead vertical force P. The force sits at the interior boundary
     of a two-domain SlidingBeam2D (xi-lengths L/2 each) whose material coordinate is
     prescribed, X_2(t) = x0 + v t, starting at X_2(0) = x0 != xi_2 (docs/theory.md §T-2):
     the mesh follows the load and both domains stay resolved. At x = 9.5 m the force is
     removed and the boundary is stopped smoothly (constant deceleration over 0.5/v s),
     followed by 0.5 s of free vibration. Reference: the modal series (Fryba), in
     tests/integration/test_moving_load.cpp. -->
<scene name="moving_load_bridge">
  <parameter name="v" value="20"/>
  <parameter name="n" value="64"/>
  <parameter name="L" value="10"/>
  <parameter name="P" value="-1000"/>
  <parameter name="x0" value="0.5"/>
  <parameter name="x1" value="9.5"/>
  <parameter name="t1" value="(x1 - x0)/v"/>
  <parameter name="Dstop" value="0.5/v"/>
  <parameter name="dt" value="1e-3"/>
  <parameter name="tEnd" value="t1 + 0.5"/>
  <slidingBeam name="bridge" EA="1e10" GA="1e10" EI="1e6" rhoA="100" rhoI="1e-3">
    <domain name="left" length="L/2" elements="n/2" X0="0"/>
    <domain name="right" length="L/2" elements="n/2" X0="x0"/>
  </slidingBeam>
  <boundary beam="bridge" at="left.end"
            kinematic="t &lt; t1 ? x0 + v*t : (t &lt; t1 + Dstop ? x1 + v*(t - t1) - v*(t - t1)^2/(2*Dstop) : x1 + v*Dstop/2)"
            velocity="t &lt; t1 ? v : (t &lt; t1 + Dstop ? v - v*(t - t1)/Dstop : 0)"
            acceleration="t &lt; t1 ? 0 : (t &lt; t1 + Dstop ? -v/Dstop : 0)"/>
  <fix name="left_pin" beam="bridge" xi="0" coordinates="u1 u2"/>
  <fix name="right_pin" beam="bridge" xi="L" coordinates="u2"/>
  <pointLoad name="load" beam="bridge" at="left.end" F2="P" scale="t &lt; t1 ? 1 : 0"/>
  <sensor name="mid" beam="bridge" material="L/2" fields="u2"/>
  <sensor name="load_position" beam="bridge" boundary="left.end" fields="X u2"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.05"/>
</scene>
