<!-- Second formulation for models/paper/axially_moving_beam.xml at v0 = 0: the same
     pre-strained span modelled with conventional BeamGE2D elements on the material
     coordinate X in [0, L]. The mid-span deflection is read at the material point
     currently at x = D/2 (sensor "axial", interpolated). -->
<scene name="axially_moving_beam_gebt">
  <parameter name="T" value="1"/>
  <parameter name="n" value="128"/>
  <parameter name="h0" value="0.4"/>
  <parameter name="D" value="1"/>
  <parameter name="eps0" value="0.1"/>
  <parameter name="L" value="D/(1+eps0)"/>
  <parameter name="dt" value="1e-3"/>
  <parameter name="tEnd" value="5"/>
  <beam name="beam" start="0 0" end="L 0" elements="n" EA="1" GA="5/6*1/2" EI="0.05^2/12" rhoA="1" rhoI="0.05^2/12"/>
  <initial beam="beam" u1="(D/L - 1)*xi"/>
  <fix name="left_support" beam="beam" xi="0" coordinates="u1 u2 theta"/>
  <prescribe name="right_axial" beam="beam" xi="L" coordinate="u1" value="D - L"/>
  <prescribe name="right_lift" beam="beam" xi="L" coordinate="u2"
             value="t &lt; T ? 0.5*h0*(1 - cos(pi*t/T)) : h0"
             velocity="t &lt; T ? 0.5*h0*pi/T*sin(pi*t/T) : 0"
             acceleration="t &lt; T ? 0.5*h0*(pi/T)^2*cos(pi*t/T) : 0"/>
  <fix name="right_rotation" beam="beam" xi="L" coordinates="theta"/>
  <sensor name="mid" beam="beam" axial="D/2" fields="u1 u2 X"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>
  <output vtkEvery="0.5"/>
</scene>
