<?xml version="1.0" encoding="UTF-8"?>
<!-- A visibility that is none of local, scoped, global. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="Goto" name="g" tag="A" visibility="public"/>
  <line from="c" to="g"/>
</diagram>
