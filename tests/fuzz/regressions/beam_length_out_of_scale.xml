<!-- Lee's frame (Leo, Manuel & Rossow, J. Eng. Mech. Div. ASCE 94, 1968; the classical
     path-following benchmark of Simegrframe. -->
<scene name="lee_frame">
  <parameter name="n" value="10"/>
  <parameter name="E" value="7.2e6"/>
  <parameter name="step" value="200"/>
  <parameter name="increments" value="400"/>
  <beam name="frame" corners="4444444444444444444444444444444444444444444444444444444444444444444444444444440 0; 0 120; 120 120" elements="n" EA="E*6" GA="5/6*E/2.6*6" EI="E*2"
        rhoA="1" rhoI="1"/>
  <fix name="foot" beam="frame" xi="0" coordinates="u1 u2"/>
  <fix name="end" beam="frame" xi="240" coordinates="u1 u2"/>
  <pointLoad name="P" beam="frame" xi="144" F2="-1"/>
  <sensor name="lokd_pointer" beam="frame" xi="120" fields="u1 u2 theta"/>
  <static control="arcLength" step="step" maxIncrements="increments" stopSensor="load_point.u2" stopValue="-90"/>
  <output vtkEvery="0"/>
</scene>
