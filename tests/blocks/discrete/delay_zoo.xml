<?xml version="1.0" encoding="UTF-8"?>
<!--
  The delays, differences and digital filters of issue 18 (Delay,
  Difference, DiscreteDerivative, TappedDelay, DiscreteFIR,
  DiscreteFilter, DiscreteZeroPole) at two discrete rates, one with an
  offset, sampling continuous sines, some coefficients depending on the
  param g (swept by the batch test).  The last column, the sine itself,
  keeps the Mux continuous, so that the trace shows every hit; a Delay
  with a reset input and one in a feedback loop (its lack of
  feedthrough breaks it) come after it, then filters of degree 0 (gains).  The
  reference, delay_zoo_ref.csv, comes from delay_zoo_ref.py (at g = 2):
  closed forms for the delays and differences, scipy.signal.lfilter for
  the filters (zpk2tf for the zero-pole one), not blockc.
-->
<diagram name="delay_zoo">
  <solver method="rk4" step="0.01" stop="1"/>
  <param name="g" value="2"/>
  <block type="Sine" name="src" frequency="3"/>
  <block type="Sine" name="fast" frequency="7" phase="0.5"/>
  <block type="Mux" name="pair" inputs="2"/>
  <block type="Delay" name="d3" length="3" ic="0.25" sample="0.05"/>
  <block type="Delay" name="dvec" length="2" ic="[1 2]" sample="0.02"/>
  <block type="Difference" name="diff" ic="0.1" sample="0.05"/>
  <block type="DiscreteDerivative" name="dd" gain="g" ic="0.3" sample="0.02"/>
  <block type="TappedDelay" name="td" length="3" ic="[1 2 3]" order="newest" sample="0.05"/>
  <block type="TappedDelay" name="tdo" length="2" ic="-1" sample="[0.05 0.02]"/>
  <block type="DiscreteFIR" name="fir" num="[0.5 0.3 -0.1*g]" sample="0.02"/>
  <block type="DiscreteFIR" name="fir0" num="[0 1 0.5]" sample="[0.05 0.02]"/>
  <block type="DiscreteFilter" name="filt" num="[0.2 0.3]" den="[g -0.8 0.3]" sample="0.02"/>
  <block type="DiscreteFilter" name="filt2" num="[1 0.5 0.25]" den="[1 -0.5]" sample="0.05"/>
  <block type="DiscreteZeroPole" name="zp" zeros="0.5" poles="[0.9 -0.3]" gain="0.75*g" sample="0.02"/>
  <block type="DiscreteZeroPole" name="zp2" zeros="[-1 0.2]" poles="[0.8 0.5]" gain="0.7" sample="0.05"/>
  <block type="Delay" name="dreset" length="2" ic="0.5" reset="either" sample="0.05"/>
  <block type="Sum" name="fb" signs="++"/>
  <block type="Delay" name="dloop" length="3" ic="0.1" sample="0.02"/>
  <block type="DiscreteFilter" name="fgain" num="2" den="4" sample="0.02"/>
  <block type="DiscreteZeroPole" name="zgain" gain="3" sample="0.02"/>
  <block type="DiscreteFIR" name="firgain" num="5" sample="0.02"/>
  <block type="Mux" name="all" inputs="18"/>
  <block type="Outport" name="y"/>
  <line from="src" to="pair:1"/>
  <line from="fast" to="pair:2"/>
  <line from="src" to="d3"/>
  <line from="pair" to="dvec"/>
  <line from="src" to="diff"/>
  <line from="src" to="dd"/>
  <line from="src" to="td"/>
  <line from="fast" to="tdo"/>
  <line from="src" to="fir"/>
  <line from="pair" to="fir0"/>
  <line from="src" to="filt"/>
  <line from="src" to="filt2"/>
  <line from="fast" to="zp"/>
  <line from="src" to="zp2"/>
  <line from="d3" to="all:1"/>
  <line from="dvec" to="all:2"/>
  <line from="diff" to="all:3"/>
  <line from="dd" to="all:4"/>
  <line from="td" to="all:5"/>
  <line from="tdo" to="all:6"/>
  <line from="fir" to="all:7"/>
  <line from="fir0" to="all:8"/>
  <line from="filt" to="all:9"/>
  <line from="filt2" to="all:10"/>
  <line from="zp" to="all:11"/>
  <line from="zp2" to="all:12"/>
  <line from="src" to="dreset:1"/>
  <line from="fast" to="dreset:2"/>
  <line from="src" to="all:13"/>
  <line from="dreset" to="all:14"/>
  <line from="src" to="fb:1"/>
  <line from="dloop" to="fb:2"/>
  <line from="fb" to="dloop"/>
  <line from="dloop" to="all:15"/>
  <line from="src" to="fgain"/>
  <line from="src" to="zgain"/>
  <line from="src" to="firgain"/>
  <line from="fgain" to="all:16"/>
  <line from="zgain" to="all:17"/>
  <line from="firgain" to="all:18"/>
  <line from="all" to="y"/>
</diagram>
