<?xml version="1.0" encoding="UTF-8"?>
<!-- BusSelectors naming elements the bus lacks: 'x' at the top, 'a.b'
     where a is a signal, not a bus, and 'n.z' in the nested bus n. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="BusCreator" name="inner" inputs="1" names="y"/>
  <block type="BusCreator" name="bus" inputs="3" names="a b n"/>
  <block type="BusSelector" name="s1" signals="a x"/>
  <block type="BusSelector" name="s2" signals="a.b"/>
  <block type="BusSelector" name="s3" signals="n.z"/>
  <block type="Terminator" name="t1"/>
  <block type="Terminator" name="t2"/>
  <block type="Terminator" name="t3"/>
  <block type="Terminator" name="t4"/>
  <line from="c" to="inner"/>
  <line from="c" to="bus:1"/>
  <line from="c" to="bus:2"/>
  <line from="inner" to="bus:3"/>
  <line from="bus" to="s1"/>
  <line from="bus" to="s2"/>
  <line from="bus" to="s3"/>
  <line from="s1:1" to="t1"/>
  <line from="s1:2" to="t2"/>
  <line from="s2" to="t3"/>
  <line from="s3" to="t4"/>
</diagram>
