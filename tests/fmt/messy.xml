<?xml version='1.0'?>
<!-- A diagram written by hand, carelessly: blockc fmt's test input. -->
<?editor layout="auto"?>
<diagram   name='messy'>
<param value="1e3" name="k"/>
    <param tunable="false" name="tau" value=".50"/>   <!-- spelled as written -->
	<solver stop="1E1" step="0.001"  method="rk4"></solver>


    <block name="src" type="Step" after='+2' time="1.0" before="0"/>
        <block type="Gain" k='k*[1 0.5]&apos;' name="g" sample="-1" partition="0"/>
  <!--
      A multi-line comment, kept as written,   
      its indentation too (the spaces ending a line go).
  -->
  <block type="TransferFcn" name="a_transfer_function_with_a_long_name" den="[tau 1 0.25 0.125]" num="[1 2]"/>
  <block zeta="z" type="Sum" name="s" alpha="a"   signs="+-"/>
  <subsystem sample="0.1" name="inner"><!-- first -->

    <block type="Inport" name="u"/>
    <block type="Outport" name="y"/><!-- trailing --> <!-- and another -->
    <line to="y" from="u"></line>

  </subsystem>
  <subsystem name="empty"></subsystem>
  <block type="Outport" name="out" />
  <line from="src" to="g"/><line from="g" to="s:1"/>
</diagram>
<!-- after the root -->
