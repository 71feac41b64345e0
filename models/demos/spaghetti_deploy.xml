<!-- Deployment from fully stowed (docs/theory.md §T-14.4, docs/validation.md "Deployment
     from stowed"): the beam of the sliding spaghetti (6 m, E = 1e7 Pa, 1 m x 0.2 m, 1000
     kg/m3) lies entirely in the guide, its tip at the opening (x = 1 m), with its weight
     on the guide. Its inner end is pushed out at v = 1 m/s (velocity ramps of Ta at both
     ends) until s_out = 5 m hang outside, then held. The outside domain starts empty
     (elements="0") and is born once the tip has passed the opening by birthLength; the
     mesh is re-referenced as it grows. -->
<scene name="spaghetti_deploy">
  <parameter name="n" value="600"/>
  <parameter name="v" value="1"/>
  <parameter name="s_out" value="5"/>
  <parameter name="Ta" value="0.5"/>
  <parameter name="T1" value="s_out/v + Ta"/>
  <parameter name="dt" value="5e-4"/>
  <parameter name="tEnd" value="8"/>
  <parameter name="remesh" value="20"/>
  <!-- clamp = 1 holds the section at the opening (fixRotation): a tight sleeve; 0 is the
       paper's guide, which lets the opening section rotate (docs/guide-opening.md). -->
  <parameter name="clamp" value="0"/>
  <slidingBeam name="beam" E="1e7" nu="0" shearFactor="5/6" rho="1e3" b="1" h="0.2" origin="-5 0"
               remeshRatio="remesh">
    <domain name="inside" length="1" elements="n"/>
    <domain name="outside" length="5" elements="0"/>
  </slidingBeam>
  <!-- Pushed distance s(t): cosine velocity ramps over Ta, s(T1) = s_out, held after. -->
  <prescribe name="push" beam="beam" xi="0" coordinate="u1"
             value="t &lt; Ta ? v*(t/2 - Ta/(2*pi)*sin(pi*t/Ta)) : (t &lt; T1 - Ta ? v*(t - Ta/2) : (t &lt; T1 ? s_out - v*((T1 - t)/2 - Ta/(2*pi)*sin(pi*(T1 - t)/Ta)) : s_out))"
             velocity="t &lt; Ta ? v*0.5*(1 - cos(pi*t/Ta)) : (t &lt; T1 - Ta ? v : (t &lt; T1 ? v*0.5*(1 - cos(pi*(T1 - t)/Ta)) : 0))"
             acceleration="t &lt; Ta ? v*0.5*pi/Ta*sin(pi*t/Ta) : (t &lt; T1 - Ta ? 0 : (t &lt; T1 ? -v*0.5*pi/Ta*sin(pi*(T1 - t)/Ta) : 0))"/>
  <prismaticGuide name="guide" beam="beam" domain="inside" opening="1 0" direction="1 0" fixRotation="clamp"/>
  <distributedLoad name="weight" beam="beam" f2="-200"/>
  <sensor name="tip" beam="beam" xi="6" fields="x y u2"/>
  <sensor name="outside" beam="beam" domain="outside" fields="length"/>
  <sensor name="opening" beam="beam" boundary="inside.end" fields="X"/>
  <sensor name="push" beam="beam" xi="0" fields="u1"/>
  <sensor name="energy" energy="1"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd" maxHalvings="8"/>
  <output vtkEvery="0.1"/>
</scene>
