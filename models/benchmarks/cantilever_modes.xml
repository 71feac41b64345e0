<!-- Free vibration of a clamped cantilever, Timoshenko section (docs/theory.md §T-12).
     L = 1, EI = 1, rhoA = 1; slenderness s = L/r with r the radius of gyration, so that
     EA = EI s²/L², rhoI = rhoA L²/s², GA = kappa EA/(2(1 + nu)), kappa = 5/6, nu = 0.3.
     Reference: tests/integration/test_modes_cantilever.cpp solves the Timoshenko
     equations exactly (transfer matrix); as s grows the bending frequencies tend to the
     Euler-Bernoulli omega_n = (beta_n L)² sqrt(EI/(rhoA L^4)), beta_n L = 1.8751, 4.6941,
     7.8548, 10.9955, 14.1372. Axial modes appear in the spectrum too (the first at
     omega = (pi/2) s for these values). -->
<scene name="cantilever_modes">
  <parameter name="s" value="1000"/>
  <parameter name="n" value="64"/>
  <parameter name="modes" value="8"/>
  <parameter name="L" value="1"/>
  <parameter name="EI" value="1"/>
  <parameter name="rhoA" value="1"/>
  <parameter name="EA" value="EI*s^2/L^2"/>
  <beam name="beam" start="0 0" end="L 0" elements="n" EA="EA" GA="5/6*EA/(2*1.3)" EI="EI" rhoA="rhoA"
        rhoI="rhoA*L^2/s^2"/>
  <fix name="clamp" beam="beam" xi="0" coordinates="u1 u2 theta"/>
  <sensor name="tip" beam="beam" xi="L" fields="u1 u2 theta"/>
  <eigen modes="modes"/>
</scene>
