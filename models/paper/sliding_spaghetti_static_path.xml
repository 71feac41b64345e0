<!-- Extended sliding spaghetti under increasing weight, traced by arc length (docs/theory.md
     §T-13, the static model of §T-11.2, paper §4.3): the load factor lambda scales the
     weight to lambdaMax times the paper's, to large deflection; the material point at the
     opening X_2, and so the outside length, is an unknown of every increment.
     The paper's state (lambda = 1):
     A 6 m beam, 1 m inside a straight rigid guide along e1 (opening at x = 1 m), 5 m
     outside, deflected by its weight f2 = -200 N/m per reference length. The opening's
     material point X_2 is an unknown. Reference (600 elements): u1(L) = -0.548784 m,
     u2(L) = -2.144722 m; without the guide-opening term -0.548704 m, -2.145017 m. -->
<scene name="sliding_spaghetti_static_path">
  <parameter name="n_in" value="100"/>
  <parameter name="n_out" value="500"/>
  <parameter name="opening_term" value="1"/>
  <parameter name="lambdaMax" value="4"/>
  <parameter name="step" value="0.05"/>
  <slidingBeam name="beam" E="1e7" nu="0" shearFactor="5/6" rho="1e3" b="1" h="0.2">
    <domain name="inside" length="1" elements="n_in"/>
    <domain name="outside" length="5" elements="n_out"/>
  </slidingBeam>
  <fix name="tip_axial" beam="beam" xi="0" coordinates="u1"/>
  <prismaticGuide name="guide" beam="beam" domain="inside" opening="1 0" direction="1 0"
                  openingTerm="opening_term"/>
  <distributedLoad name="weight" beam="beam" f2="-200"/>
  <sensor name="tip" beam="beam" xi="6" fields="u1 u2 theta"/>
  <sensor name="opening" beam="beam" boundary="inside.end" fields="X u1"/>
  <sensor name="guide" constraint="guide"/>
  <static control="arcLength" step="step" lambdaMax="lambdaMax" maxIncrements="2000"/>
  <output vtkEvery="0"/>
</scene>
