<?xml version="1.0" encoding="UTF-8"?>
<!-- An If condition that does not parse, and one that names an input the block does not have. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="If" name="a" if="u1 > > 0"/>
  <block type="If" name="b" if="u1 > 0" elseif="u2 &lt; 0"/>
</diagram>
