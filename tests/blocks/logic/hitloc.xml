<?xml version="1.0" encoding="UTF-8"?>
<!-- HitCrossing with locate="yes": a sine's crossings of 0 (either
     direction) and of 0.3 (rising), located within the 0.01 s step by
     the line through the two major steps around each (output 2, held
     between crossings).  hitloc_ref.py computes the same from the
     sampled sine and checks the located times against the exact
     crossings. -->
<diagram name="hitloc">
  <solver method="rk4" step="0.01" stop="3"/>
  <param name="g" value="1"/>
  <block type="Sine" name="u" amplitude="g" frequency="4" phase="0.1"/>
  <block type="HitCrossing" name="zero" locate="yes"/>
  <block type="HitCrossing" name="level" offset="0.3" direction="rising"
         locate="yes"/>
  <block type="Outport" name="zero_hit"/>
  <block type="Outport" name="zero_time"/>
  <block type="Outport" name="level_hit"/>
  <block type="Outport" name="level_time"/>
  <line from="u" to="zero"/>
  <line from="u" to="level"/>
  <line from="zero:1" to="zero_hit"/>
  <line from="zero:2" to="zero_time"/>
  <line from="level:1" to="level_hit"/>
  <line from="level:2" to="level_time"/>
</diagram>
