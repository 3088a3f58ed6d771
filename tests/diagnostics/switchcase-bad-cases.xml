<?xml version="1.0" encoding="UTF-8"?>
<!-- SwitchCase cases that are not integers, repeat a value, or do not parse. -->
<diagram name="m">
  <block type="SwitchCase" name="a" cases="{1, 2.5}"/>
  <block type="SwitchCase" name="b" cases="{1, [2 1]}"/>
  <block type="SwitchCase" name="c" cases="{1, [2 3}"/>
  <block type="SwitchCase" name="d" cases="{}"/>
</diagram>
