<!-- A RateLimiter's falling rate must not be positive. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="RateLimiter" name="r" rising="1" falling="1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="r"/>
  <line from="r" to="y"/>
</diagram>
