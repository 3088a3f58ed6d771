<?xml version="1.0" encoding="UTF-8"?>
<!-- Not well-formed: the Gain's tag is never closed.  blockc fmt must
     report it as blockc does and write nothing. -->
<diagram name="malformed">
  <block type="Clock"   name="t"/>
  <block type="Gain" name="g" k="2">
  <line from="t" to="g"/>
</diagram>
