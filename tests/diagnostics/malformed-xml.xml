<!-- An end tag that does not match its start tag. -->
<diagram name="m">
  <block type="Clock" name="c">
  <block type="Outport" name="y"/>
</diagram>
