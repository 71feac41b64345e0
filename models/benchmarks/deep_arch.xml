<!-- Deep circular arch (DaDeppo & Schmidt, Acta Mech. 1975; Simo & Vu-Quoc, J. Appl.
     Mech. 53, 1986): radius R = 100, opening 215 degrees, clamped at the left support,
     hinged at the right, a vertical point load at the crown. Nearly inextensible section
     (EI = 1e6, EA = GA = 1e10). Reference: the inextensible limit load
     P_cr R^2/EI = 8.97 (DaDeppo & Schmidt), i.e. 897 here; the path snaps through past it.
     Reference load 1 downward: lambda is P. -->
<scene name="deep_arch">
  <parameter name="n" value="80"/>
  <parameter name="R" value="100"/>
  <parameter name="a" value="215/180*pi"/>
  <parameter name="step" value="20"/>
  <parameter name="increments" value="400"/>
  <!-- the beam parameter is the length of the chord polygon -->
  <parameter name="Lp" value="n*2*R*sin(a/(2*n))"/>
  <beam name="arch" start="R*cos(pi/2 + a/2), R*sin(pi/2 + a/2)" end="R*cos(pi/2 - a/2), R*sin(pi/2 - a/2)"
        sweep="-a" elements="n" EA="1e10" GA="1e10" EI="1e6" rhoA="1" rhoI="1"/>
  <fix name="clamp" beam="arch" xi="0" coordinates="u1 u2 theta"/>
  <fix name="hinge" beam="arch" xi="Lp" coordinates="u1 u2"/>
  <pointLoad name="P" beam="arch" xi="Lp/2" F2="-1"/>
  <sensor name="crown" beam="arch" xi="Lp/2" fields="u1 u2 x y"/>
  <static control="arcLength" step="step" maxIncrements="increments" stopSensor="crown.u2" stopValue="-150"/>
  <output vtkEvery="0"/>
</scene>
