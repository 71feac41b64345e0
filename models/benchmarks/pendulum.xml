<!-- A compound pendulum: a slender rigid rod (m = 1 kg, length 1 m) hanging from a
     revolute joint at one end, released from rest at angle theta0. Reference: the exact
     period T = 4 sqrt(J_O/(m g d)) K(sin(theta0/2)) (tests/integration/test_rigid_bodies.cpp).
     Rigid joints make an index-3 DAE on which the undamped trapezoidal rule is only
     weakly stable (the multipliers' oscillation grows until Newton fails, here after
     about 3 s): use generalized-alpha. The velocity error of a Newton iterate is about
     tol/dt, so energy checks on rigid systems need a tight tolerance. -->
<scene name="pendulum">
  <parameter name="theta0" value="2"/>
  <parameter name="m" value="1"/>
  <parameter name="len" value="1"/>
  <parameter name="g" value="9.81"/>
  <parameter name="d" value="len/2"/>
  <parameter name="dt" value="5e-4"/>
  <parameter name="tEnd" value="10"/>
  <rigidBody name="rod" m="m" J="m*len^2/12" position="d*sin(theta0), -d*cos(theta0)" angle="theta0"
             shape="box" size="0.05 len"/>
  <joint name="pivot" type="revolute" point1="0 0" body2="rod" point2="0 d"/>
  <gravity g="0 -g"/>
  <sensor name="rod" body="rod" fields="x y phi omega"/>
  <sensor name="pivot" constraint="pivot"/>
  <sensor name="energy" energy="1"/>
  <dynamic integrator="generalizedAlpha" rhoInf="0.9" dt="dt" tEnd="tEnd" tol="1e-12"/>
  <output vtkEvery="0.1"/>
</scene>
