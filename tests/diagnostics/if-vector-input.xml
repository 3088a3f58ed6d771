<?xml version="1.0" encoding="UTF-8"?>
<!-- An If with a 2-wide input: its inputs are scalars. -->
<diagram name="m">
  <block type="Constant" name="c" value="[1 2]"/>
  <block type="If" name="sel" if="u1 > 0"/>
  <line from="c" to="sel"/>
</diagram>
