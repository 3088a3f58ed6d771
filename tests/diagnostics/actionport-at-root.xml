<?xml version="1.0" encoding="UTF-8"?>
<!-- An ActionPort in the root system. -->
<diagram name="m">
  <block type="ActionPort" name="act"/>
</diagram>
