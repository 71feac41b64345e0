<!-- Cantilever rolled up by an end moment M = m·2π EI/L (Simo & Vu-Quoc 1986).
     At m = 1 the beam closes into a full circle; with one-point integration the discrete
     beam becomes a regular polygon (see docs/validation.md). -->
<scene name="cantilever_end_moment">
  <parameter name="m" value="1"/>
  <parameter name="n" value="32"/>
  <parameter name="L" value="1"/>
  <parameter name="EI" value="1"/>
  <parameter name="steps" value="max(4, ceil(20*m))"/>
  <beam name="beam" start="0 0" end="L 0" elements="n" EA="1e4" GA="1e4" EI="EI" rhoA="1" rhoI="1e-3"/>
  <fix name="clamp" beam="beam" xi="0" coordinates="u1 u2 theta"/>
  <pointLoad name="M" beam="beam" xi="L" M="m*2*pi*EI/L"/>
  <sensor name="tip" beam="beam" xi="L" fields="u1 u2 theta"/>
  <static loadSteps="steps"/>
</scene>
