<!-- A DiscreteFIR with num(1) != 0 feeds through: fed back through a Sum,
     it closes an algebraic loop (with num(1) = 0 it would break it). -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="Sum" name="add" signs="++"/>
  <block type="DiscreteFIR" name="f" num="[1 0.5]" sample="0.02"/>
  <block type="Outport" name="y"/>
  <line from="s" to="add:1"/>
  <line from="f" to="add:2"/>
  <line from="add" to="f"/>
  <line from="f" to="y"/>
</diagram>
