<!-- Lee's frame (Lee, Manuel & Rossow, J. Eng. Mech. Div. ASCE 94, 1968; the classical
     path-following benchmark of Simo & Vu-Quoc 1986, Crisfield 1991 and others): two
     members of length 120, A = 6, I = 2, E = 7.2e6 (nu = 0.3, shear factor 5/6), a rigid
     corner, pinned at the foot of the column and at the free end of the beam, a vertical
     load at 24 from the corner. Reference load 1 downward: the load factor, column
     `lambda` of sensors.csv, is the load P. Traced by arc length through the limit load
     (about 18.5), the snap-back and beyond. Reference: tests/integration/
     test_lee_frame.cpp shoots the Reissner beam equations of the frame. -->
<scene name="lee_frame">
  <parameter name="n" value="20"/>
  <parameter name="E" value="7.2e6"/>
  <parameter name="step" value="200"/>
  <parameter name="increments" value="400"/>
  <beam name="frame" corners="0 0; 0 120; 120 120" elements="n" EA="E*6" GA="5/6*E/2.6*6" EI="E*2"
        rhoA="1" rhoI="1"/>
  <fix name="foot" beam="frame" xi="0" coordinates="u1 u2"/>
  <fix name="end" beam="frame" xi="240" coordinates="u1 u2"/>
  <pointLoad name="P" beam="frame" xi="144" F2="-1"/>
  <sensor name="load_point" beam="frame" xi="144" fields="u1 u2 theta"/>
  <sensor name="corner" beam="frame" xi="120" fields="u1 u2 theta"/>
  <static control="arcLength" step="step" maxIncrements="increments" stopSensor="load_point.u2" stopValue="-90"/>
  <output vtkEvery="0"/>
</scene>
