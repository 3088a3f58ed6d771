<?xml version="1.0" encoding="UTF-8"?>
<!-- A BusSelector fed by no bus; one that concatenates a nested bus; one
     with an unknown outputmode. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="BusCreator" name="inner"/>
  <block type="BusCreator" name="bus"/>
  <block type="BusSelector" name="s1" signals="a"/>
  <block type="BusSelector" name="s2" signals="signal1 signal2"
         outputmode="vector"/>
  <block type="Terminator" name="t1"/>
  <block type="Terminator" name="t2"/>
  <line from="c" to="inner:1"/>
  <line from="c" to="inner:2"/>
  <line from="inner" to="bus:1"/>
  <line from="c" to="bus:2"/>
  <line from="c" to="s1"/>
  <line from="bus" to="s2"/>
  <line from="s1" to="t1"/>
  <line from="s2" to="t2"/>
</diagram>
