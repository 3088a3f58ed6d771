<?xml version="1.0" encoding="UTF-8"?>
<!-- A BusCreator naming two elements alike, and one with fewer names
     than inputs. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="BusCreator" name="bus" inputs="2" names="a a"/>
  <block type="BusCreator" name="bus2" inputs="3" names="a b"/>
  <line from="c" to="bus:1"/>
  <line from="c" to="bus:2"/>
</diagram>
