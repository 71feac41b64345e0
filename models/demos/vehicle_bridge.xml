<!-- A vehicle crossing a flexible bridge (the beam of moving_load_bridge.xml). The
     vehicle is a RigidBody2D pushed along by a prescribed horizontal motion; it rests on
     a wheel (a light body at the same horizontal position) through a vertical
     spring-damper, and the wheel runs on the beam: a MovingSupport on the wheel holds
     the material point under it (the interior boundary X_2 follows the wheel) and
     transmits the contact force, with the concentrated-load term of docs/theory.md §T-5.3.
     The vehicle starts from rest on the statically deflected bridge and reaches the
     speed v over Tr with a cosine ramp: the material must be at rest while the mesh
     (X_2) starts to move, which it is only if the mesh starts from rest too. -->
<scene name="vehicle_bridge">
  <parameter name="v" value="20"/>
  <parameter name="n" value="64"/>
  <parameter name="L" value="10"/>
  <parameter name="M" value="100"/>
  <parameter name="k" value="2e5"/>
  <parameter name="c" value="2e3"/>
  <parameter name="x0" value="0.5"/>
  <parameter name="h" value="0.5"/>
  <parameter name="g" value="9.81"/>
  <parameter name="dt" value="1e-3"/>
  <parameter name="Tr" value="0.1"/>
  <parameter name="tEnd" value="Tr/2 + (9 - x0)/v"/>
  <slidingBeam name="bridge" EA="1e10" GA="1e10" EI="1e6" rhoA="100" rhoI="1e-3">
    <domain name="left" length="L/2" elements="n/2" X0="0"/>
    <domain name="right" length="L/2" elements="n/2" X0="x0"/>
  </slidingBeam>
  <fix name="left_pin" beam="bridge" xi="0" coordinates="u1 u2"/>
  <fix name="right_pin" beam="bridge" xi="L" coordinates="u2"/>
  <rigidBody name="wheel" m="1" J="0.01" position="x0 0" shape="circle" radius="0.05"/>
  <rigidBody name="vehicle" m="M" J="M*0.5^2/12" position="x0 h" shape="box" size="0.8 0.3"/>
  <prescribe name="wheel_x" body="wheel" coordinate="x"
             value="t &lt; Tr ? x0 + 0.5*v*(t - Tr/pi*sin(pi*t/Tr)) : x0 + v*(t - Tr/2)"
             velocity="t &lt; Tr ? 0.5*v*(1 - cos(pi*t/Tr)) : v"
             acceleration="t &lt; Tr ? 0.5*v*pi/Tr*sin(pi*t/Tr) : 0"/>
  <fix name="wheel_rotation" body="wheel" coordinates="phi"/>
  <prescribe name="vehicle_x" body="vehicle" coordinate="x"
             value="t &lt; Tr ? x0 + 0.5*v*(t - Tr/pi*sin(pi*t/Tr)) : x0 + v*(t - Tr/2)"
             velocity="t &lt; Tr ? 0.5*v*(1 - cos(pi*t/Tr)) : v"
             acceleration="t &lt; Tr ? 0.5*v*pi/Tr*sin(pi*t/Tr) : 0"/>
  <fix name="vehicle_rotation" body="vehicle" coordinates="phi"/>
  <springDamper name="suspension" k="k" c="c" body1="wheel" body2="vehicle"/>
  <movingSupport name="contact" beam="bridge" at="left.end" body="wheel" point="0 0" axial="1" transverse="1"/>
  <gravity g="0 -g"/>
  <sensor name="mid" beam="bridge" material="L/2" fields="u2"/>
  <sensor name="vehicle" body="vehicle" fields="x y vy"/>
  <sensor name="contact" constraint="contact"/>
  <sensor name="suspension" constraint="suspension"/>
  <static loadSteps="1"/>
  <dynamic integrator="generalizedAlpha" rhoInf="0.9" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.02"/>
</scene>
