<?xml version="1.0" encoding="UTF-8"?>
<!-- A scoped Goto with no GotoTagVisibility of its tag above it: the one
     in the sibling subsystem 'other' does not count. -->
<diagram name="m">
  <subsystem name="sub">
    <block type="Constant" name="c" value="1"/>
    <block type="Goto" name="g" tag="B" visibility="scoped"/>
    <block type="From" name="f" tag="B"/>
    <block type="Terminator" name="t"/>
    <line from="c" to="g"/>
    <line from="f" to="t"/>
  </subsystem>
  <subsystem name="other">
    <block type="GotoTagVisibility" name="v" tag="B"/>
  </subsystem>
</diagram>
