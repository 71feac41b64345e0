<scene><beam name="b" start="0 0" end="1 0" elements="2" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"/><prescribe beam="b" xi="1" coordinate="u2" value="sqrt(t)"/><dynamic dt="0.1" tEnd="1"/></scene>
