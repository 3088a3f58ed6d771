<?xml version="1.0" encoding="UTF-8"?>
<!-- An outputmode that is neither ports nor vector, and a signal that is
     not an element name. -->
<diagram name="m">
  <block type="BusSelector" name="s1" signals="a" outputmode="matrix"/>
  <block type="BusSelector" name="s2" signals="a..b"/>
</diagram>
