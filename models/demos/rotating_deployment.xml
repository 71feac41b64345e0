<!-- Deployment of a flexible boom from a rotating hub, in the spirit of Vu-Quoc & Li
     (1995): the hub turns about a fixed axis (spin-up to w over Ts, then constant), a
     PrismaticGuide mounted on the hub holds the stowed part of a SlidingBeam2D, and the
     boom's inner end is pushed out along the guide by a support riding on the hub, so
     that the outside length grows from 1 m by the deployed length s(t) (1.6 m at 4.5 s;
     the stowed part is used up at 5.5 s). With stowed = 1 the whole boom starts in the
     sleeve, its tip at the opening: the outside domain starts empty and is born on the
     turning hub once the tip is out by birthLength (docs/theory.md §T-14.4). -->
<scene name="rotating_deployment">
  <parameter name="w" value="0.6"/>
  <parameter name="Ts" value="2"/>
  <parameter name="vd" value="0.4"/>
  <parameter name="Td" value="1"/>
  <parameter name="r_hub" value="0.5"/>
  <parameter name="L_in" value="2"/>
  <parameter name="L_out" value="1"/>
  <parameter name="n_in" value="20"/>
  <parameter name="n_out" value="10"/>
  <parameter name="stowed" value="0"/>
  <parameter name="x0" value="r_hub - stowed*L_out"/>
  <parameter name="dt" value="2e-3"/>
  <parameter name="tEnd" value="4.5"/>
  <rigidBody name="hub" m="50" J="10" shape="circle" radius="r_hub"/>
  <prescribe name="hub_x" body="hub" coordinate="x" value="0"/>
  <prescribe name="hub_y" body="hub" coordinate="y" value="0"/>
  <prescribe name="hub_spin" body="hub" coordinate="phi"
             value="t &lt; Ts ? 0.5*w*(t - Ts/pi*sin(pi*t/Ts)) : w*(t - Ts/2)"
             velocity="t &lt; Ts ? w*0.5*(1 - cos(pi*t/Ts)) : w"
             acceleration="t &lt; Ts ? w*0.5*pi/Ts*sin(pi*t/Ts) : 0"/>
  <!-- From stowed the outside grows from nothing: re-referenced at ratio 2 to keep it resolved. -->
  <slidingBeam name="boom" E="7e10" nu="0.3" rho="2700" b="0.02" h="0.01" origin="x0 0"
               remeshRatio="stowed ? 2 : 20">
    <domain name="inside" length="L_in" elements="stowed ? n_in + n_out : n_in"/>
    <domain name="outside" length="L_out" elements="stowed ? 0 : n_out"/>
  </slidingBeam>
  <prismaticGuide name="sleeve" beam="boom" domain="inside" body="hub" opening="r_hub + L_in, 0" direction="1 0"/>
  <!-- Deployed length s(t): ramp-up of the rate vd over Td, then constant. -->
  <movingSupport name="drive" beam="boom" at="inside.start" body="hub" point="x0 0" axial="1" transverse="0"
                 x="t &lt; Td ? vd*(t/2 - Td/(2*pi)*sin(pi*t/Td)) : vd*(t - Td/2)"/>
  <sensor name="tip" beam="boom" xi="L_in + L_out" fields="x y" frame="hub"/>
  <sensor name="outside" beam="boom" domain="outside" fields="length"/>
  <sensor name="opening" beam="boom" boundary="inside.end" fields="X"/>
  <sensor name="hub" body="hub" fields="phi omega"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.1"/>
</scene>
