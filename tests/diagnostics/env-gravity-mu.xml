<!-- Gravity: mu and a must be > 0, J2 finite; every one reported. -->
<diagram name="m">
  <block type="Constant" name="r" value="[6378137 0 0]"/>
  <block type="Gravity" name="g" mu="0" j2="inf" a="0"/>
  <block type="Outport" name="y"/>
  <line from="r" to="g"/>
  <line from="g" to="y"/>
</diagram>
