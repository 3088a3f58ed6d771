<!-- A MultiportSwitch without data inputs. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="MultiportSwitch" name="sw" inputs="0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="sw:1"/>
  <line from="sw" to="y"/>
</diagram>
