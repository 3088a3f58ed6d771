<?xml version="1.0" encoding="UTF-8"?>
<!-- Latin-1 bytes in a file that says UTF-8: the é of café. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
