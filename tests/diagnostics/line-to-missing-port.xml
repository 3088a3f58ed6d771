<!-- A line to input 3 of a Sum that has 2 inputs. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Outport" name="y"/>
  <line from="c" to="s:1"/>
  <line from="c" to="s:2"/>
  <line from="c" to="s:3"/>
  <line from="s" to="y"/>
</diagram>
