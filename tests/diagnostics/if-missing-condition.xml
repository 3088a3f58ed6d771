<?xml version="1.0" encoding="UTF-8"?>
<!-- An If without its if attribute. -->
<diagram name="m">
  <block type="If" name="a" inputs="1"/>
</diagram>
