<!-- Extended sliding spaghetti, dynamics (docs/theory.md §T-11.2, paper §4.3): from the
     static state under f2 = -200 N/m, the left tip is pulled back with the prescribed
     acceleration s'' = -2 a0 t/T (t < T/2), -2 a0 (1 - t/T) (T/2 <= t < T), 0 after, so
     that the beam is retrieved into the guide at 1 m/s after T = 2 s.
     Trapezoidal rule, dt = 5e-4 s, to t = 4 s; VTK every 50 ms. matrixCost: a new
     iteration matrix costs about 12 residual evaluations here (docs/theory.md (T-67)). -->
<scene name="sliding_spaghetti">
  <parameter name="n_in" value="100"/>
  <parameter name="n_out" value="500"/>
  <parameter name="opening_term" value="1"/>
  <parameter name="a0" value="1"/>
  <parameter name="T" value="2"/>
  <parameter name="dt" value="5e-4"/>
  <parameter name="tEnd" value="4"/>
  <slidingBeam name="beam" E="1e7" nu="0" shearFactor="5/6" rho="1e3" b="1" h="0.2">
    <domain name="inside" length="1" elements="n_in"/>
    <domain name="outside" length="5" elements="n_out"/>
  </slidingBeam>
  <prescribe name="tip_motion" beam="beam" xi="0" coordinate="u1"
             acceleration="t &lt; T/2 ? -2*a0*t/T : (t &lt; T ? -2*a0*(1 - t/T) : 0)"/>
  <prismaticGuide name="guide" beam="beam" domain="inside" opening="1 0" direction="1 0"
                  openingTerm="opening_term"/>
  <distributedLoad name="weight" beam="beam" f2="-200"/>
  <sensor name="tip" beam="beam" xi="6" fields="u1 u2"/>
  <sensor name="opening" beam="beam" boundary="inside.end" fields="X"/>
  <sensor name="retrieval" beam="beam" xi="0" fields="u1"/>
  <sensor name="outside" beam="beam" domain="outside" fields="length"/>
  <static loadSteps="10"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd" maxHalvings="8" matrixCost="12"/>
  <output vtkEvery="0.05"/>
</scene>
