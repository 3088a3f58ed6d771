<!-- LookupND takes one to four inputs. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="LookupND" name="g" dims="5"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
