<!-- Modes of a pinned-pinned travelling beam (docs/theory.md §T-12.2, Wickert & Mote
     1990): a span of length L between two spatially fixed supports, material flowing
     through at the spatial speed v, axial tension P. SlidingBeam2D control volume as in
     models/paper/axially_moving_beam.xml: both domain boundaries are material points
     supplied at v/(1 + eps0) reference length per second, eps0 = P/EA the pre-strain.
     Slender section (EA, GA large, rhoI = rhoA EI/EA): the Euler-Bernoulli limit holds
     to 1e-4. With P = 0 the lowest frequency vanishes at v_c = (pi/L) sqrt(EI/rhoA)
     (divergence); with tension v_c² = (P + pi² EI/L²)/rhoA. Reference: a Galerkin
     expansion in sine modes (tests/integration/test_modes_travelling.cpp); with
     EI -> 0 the travelling string omega_n = n pi (c² - v²)/(c L), c² = P/rhoA. -->
<scene name="travelling_beam_modes">
  <parameter name="v" value="0"/>
  <parameter name="P" value="0"/>
  <parameter name="L" value="1"/>
  <parameter name="EI" value="1"/>
  <parameter name="rhoA" value="1"/>
  <parameter name="EA" value="1e7"/>
  <parameter name="n" value="64"/>
  <parameter name="modes" value="6"/>
  <parameter name="eps0" value="P/EA"/>
  <parameter name="v0" value="v/(1 + eps0)"/>
  <slidingBeam name="beam" EA="EA" GA="5/6*EA/2.6" EI="EI" rhoA="rhoA" rhoI="rhoA*EI/EA" endX0="L/(1 + eps0)">
    <domain name="span" length="L" elements="n" X0="0"/>
  </slidingBeam>
  <initial beam="beam" u1="eps0/(1 + eps0)*xi" u1dot="v0"/>
  <movingSupport name="left_support" beam="beam" at="span.start" point="0 0" axial="1" transverse="1"
                 supplyRate="v0"/>
  <movingSupport name="right_support" beam="beam" at="span.end" point="L 0" axial="1" transverse="1"
                 supplyRate="v0"/>
  <sensor name="quarter" beam="beam" xi="L/4" fields="u2"/>
  <sensor name="mid" beam="beam" xi="L/2" fields="u2"/>
  <eigen modes="modes" shift="-0.01"/>
</scene>
