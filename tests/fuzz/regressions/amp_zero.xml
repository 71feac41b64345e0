<scene><parameter name="a" value="1&#0;2"/><static/></scene>
