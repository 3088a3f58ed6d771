<!-- Every cell of a FromFile's file is a number (after an optional header
     row), its rows of one length; the errors point into the file,
     fromfile-bad-cell.xml.csv. -->
<diagram name="m">
  <block type="FromFile" name="tab" file="fromfile-bad-cell.xml.csv"/>
  <block type="Outport" name="y"/>
  <line from="tab" to="y"/>
</diagram>
