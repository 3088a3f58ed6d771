#!/bin/sh
# gen.sh DIR - writes the diagrams of the names test into DIR, one per
# defect, and beside each NAME.expect: "column value" lines, the value of
# each output column at t = 0, worked out by hand from the diagram, and
# NAME.args where the run takes options.
set -eu
dir=$1
n61=a_block_name_of_sixty_one_characters_that_runs_on_and_on_xyz1
[ ${#n61} -eq 61 ] || { echo "gen.sh: n61 is ${#n61} characters"; exit 1; }

# Two names agreeing in their first 63 characters once '_y' is added.
cat >"$dir/prefix63.xml" <<XML
<diagram name="prefix63">
  <solver method="rk4" step="0.1" stop="0.2"/>
  <block type="Constant" name="$n61" value="[10 20 30]"/>
  <block type="Constant" name="${n61}_yb" value="[4 5 6]"/>
  <block type="Selector" name="sel1" indices="2"/>
  <block type="Selector" name="sel2" indices="3"/>
  <block type="Outport" name="o1"/>
  <block type="Outport" name="o2"/>
  <line from="$n61" to="sel1"/>
  <line from="${n61}_yb" to="sel2"/>
  <line from="sel1" to="o1"/>
  <line from="sel2" to="o2"/>
</diagram>
XML
printf 'o1 20\no2 6\n' >"$dir/prefix63.expect"

# Three levels of subsystems: local names of 64 characters and more, a
# state, memory and a lookup table among them.
long=an_integrator_with_a_name_long_enough_to_pass_every_limit_of_c99_identifiers
cat >"$dir/deep.xml" <<XML
<diagram name="deep">
  <solver method="rk4" step="0.1" stop="0.2"/>
  <block type="Constant" name="three" value="3"/>
  <subsystem name="flight_control_system">
    <block type="Inport" name="in"/>
    <subsystem name="longitudinal_autopilot">
      <block type="Inport" name="in"/>
      <subsystem name="pitch_rate_damper">
        <block type="Inport" name="in"/>
        <block type="Gain" name="feedback_gain" k="2"/>
        <block type="Integrator" name="$long" ic="5"/>
        <block type="UnitDelay" name="a_unit_delay_of_the_pitch_rate_damper_with_a_long_name" ic="7" sample="0.1"/>
        <block type="Lookup1D" name="a_lookup_table_of_the_pitch_rate_damper_with_a_long_name" bp="[0 10]" table="[0 100]"/>
        <block type="Outport" name="gain_out"/>
        <block type="Outport" name="int_out"/>
        <block type="Outport" name="delay_out"/>
        <block type="Outport" name="lookup_out"/>
        <line from="in" to="feedback_gain"/>
        <line from="in" to="$long"/>
        <line from="in" to="a_unit_delay_of_the_pitch_rate_damper_with_a_long_name"/>
        <line from="in" to="a_lookup_table_of_the_pitch_rate_damper_with_a_long_name"/>
        <line from="feedback_gain" to="gain_out"/>
        <line from="$long" to="int_out"/>
        <line from="a_unit_delay_of_the_pitch_rate_damper_with_a_long_name" to="delay_out"/>
        <line from="a_lookup_table_of_the_pitch_rate_damper_with_a_long_name" to="lookup_out"/>
      </subsystem>
      <block type="Outport" name="g"/>
      <block type="Outport" name="i"/>
      <block type="Outport" name="d"/>
      <block type="Outport" name="l"/>
      <line from="in" to="pitch_rate_damper"/>
      <line from="pitch_rate_damper:1" to="g"/>
      <line from="pitch_rate_damper:2" to="i"/>
      <line from="pitch_rate_damper:3" to="d"/>
      <line from="pitch_rate_damper:4" to="l"/>
    </subsystem>
    <block type="Outport" name="g"/>
    <block type="Outport" name="i"/>
    <block type="Outport" name="d"/>
    <block type="Outport" name="l"/>
    <line from="in" to="longitudinal_autopilot"/>
    <line from="longitudinal_autopilot:1" to="g"/>
    <line from="longitudinal_autopilot:2" to="i"/>
    <line from="longitudinal_autopilot:3" to="d"/>
    <line from="longitudinal_autopilot:4" to="l"/>
  </subsystem>
  <block type="Outport" name="gain"/>
  <block type="Outport" name="${long}_out"/>
  <block type="Outport" name="delay"/>
  <block type="Outport" name="lookup"/>
  <line from="three" to="flight_control_system"/>
  <line from="flight_control_system:1" to="gain"/>
  <line from="flight_control_system:2" to="${long}_out"/>
  <line from="flight_control_system:3" to="delay"/>
  <line from="flight_control_system:4" to="lookup"/>
</diagram>
XML
printf 'gain 6\n%s_out 5\ndelay 7\nlookup 30\n' "$long" >"$dir/deep.expect"

# Reserved words and macros as block, port, subsystem and parameter
# names: each a Constant (or an Integrator, whose name is a state field)
# feeding an Outport of the same kind of name.
words="NAN INFINITY EOF NULL BUFSIZ SEEK_SET BLOCKC_HOSTDEV BRT_BATCH_BLOCK
brt_main stdin errno EDOM HUGE_VAL M_PI FP_NAN INT_MAX offsetof size_t
class this new delete bool true not xor MPI_COMM_WORLD cudaSuccess
reserved reserved_X reserved_NX reserved_P reserved_INLINE RESERVED_H _x _Bool_like t h x xm xs u p y dx k
k1 k6 n i j s s0 s1 times cap tick_ hit1 hit2 x0 x1 s2_0 k1_0 x_a_0
lanes_k none main"
{
	echo '<diagram name="reserved">'
	echo '  <solver method="rk4" step="0.1" stop="0.2"/>'
	echo '  <param name="EOF" value="2"/>'
	echo '  <param name="NULL" value="[1 2 3]"/>'
	echo '  <param name="class" value="4"/>'
	echo '  <param name="lanes_x" value="5"/>'
	echo '  <param name="BLOCKC_HOSTDEV" value="6"/>'
	echo '  <block type="Inport" name="stdout"/>'
	echo '  <block type="Inport" name="FILE"/>'
	echo '  <block type="Outport" name="in_stdout"/>'
	echo '  <line from="stdout" to="in_stdout"/>'
	echo '  <block type="Sum" name="inputs" signs="++"/>'
	echo '  <line from="stdout" to="inputs:1"/>'
	echo '  <line from="FILE" to="inputs:2"/>'
	echo '  <block type="Outport" name="in_sum"/>'
	echo '  <line from="inputs" to="in_sum"/>'
	k=0
	for w in $words; do
		k=$((k + 1))
		# odd: the Integrator has the name; even: the Outport
		if [ $((k % 2)) -eq 1 ]; then int=$w out=o_$w; else int=i_$w out=$w; fi
		echo "  <subsystem name=\"${w}_\">"
		echo "    <block type=\"Constant\" name=\"$w\" value=\"$k\"/>"
		echo "    <block type=\"Gain\" name=\"SEEK_END\" k=\"class\"/>"
		echo "    <block type=\"Outport\" name=\"out\"/>"
		echo "    <line from=\"$w\" to=\"SEEK_END\"/>"
		echo "    <line from=\"SEEK_END\" to=\"out\"/>"
		echo "  </subsystem>"
		echo "  <block type=\"Integrator\" name=\"$int\" ic=\"$k\"/>"
		echo "  <line from=\"${w}_\" to=\"$int\"/>"
		echo "  <block type=\"Outport\" name=\"$out\"/>"
		echo "  <line from=\"$int\" to=\"$out\"/>"
	done
	echo '  <block type="Constant" name="p_EOF" value="EOF + lanes_x + BLOCKC_HOSTDEV"/>'
	echo '  <block type="Outport" name="params"/>'
	echo '  <line from="p_EOF" to="params"/>'
	echo '  <block type="Constant" name="p_NULL" value="NULL"/>'
	echo '  <block type="Selector" name="SEEK_CUR" indices="3"/>'
	echo '  <block type="Outport" name="L_tmpnam"/>'
	echo '  <line from="p_NULL" to="SEEK_CUR"/>'
	echo '  <line from="SEEK_CUR" to="L_tmpnam"/>'
	echo '</diagram>'
} >"$dir/reserved.xml"
{
	echo 'in_stdout 0'
	echo 'in_sum 0'
	k=0
	for w in $words; do
		k=$((k + 1))
		if [ $((k % 2)) -eq 1 ]; then echo "o_$w $k"; else echo "$w $k"; fi
	done
	echo 'params 17'
	echo 'L_tmpnam 3'
} >"$dir/reserved.expect"
# --param takes the user's names: EOF + lanes_x + BLOCKC_HOSTDEV = 10 + 1 + 6
echo '--param EOF=10 --param lanes_x=1' >"$dir/reserved.args"

# Names one of whose generated identifiers is another's: the memory of
# d (d_m) and the state of d_m; a state named tick_ in a model with
# memory (the step counter); a parameter named like the lane group's
# coefficient field (lanes_f1_a, f1 and f2 being a lane group).  d_m's
# input depends on tick_'s state, so neither goes into a lane group,
# where their states would not be fields of their own.
cat >"$dir/suffix.xml" <<XML
<diagram name="suffix">
  <solver method="rk4" step="0.1" stop="0.2"/>
  <param name="lanes_f1_a" value="9"/>
  <block type="Constant" name="two" value="2"/>
  <block type="Constant" name="zero" value="0"/>
  <block type="UnitDelay" name="d" ic="1" sample="0.1"/>
  <block type="Integrator" name="d_m" ic="3"/>
  <block type="Integrator" name="tick_" ic="4"/>
  <block type="TransferFcn" name="f1" num="1" den="[1 2]"/>
  <block type="TransferFcn" name="f2" num="1" den="[1 2]"/>
  <block type="Constant" name="pa" value="lanes_f1_a"/>
  <block type="Gain" name="nought" k="0"/>
  <block type="Outport" name="od"/>
  <block type="Outport" name="odm"/>
  <block type="Outport" name="otick"/>
  <block type="Outport" name="of1"/>
  <block type="Outport" name="of2"/>
  <block type="Outport" name="opa"/>
  <line from="two" to="d"/>
  <line from="tick_" to="nought"/>
  <line from="nought" to="d_m"/>
  <line from="zero" to="tick_"/>
  <line from="two" to="f1"/>
  <line from="two" to="f2"/>
  <line from="d" to="od"/>
  <line from="d_m" to="odm"/>
  <line from="tick_" to="otick"/>
  <line from="f1" to="of1"/>
  <line from="f2" to="of2"/>
  <line from="pa" to="opa"/>
</diagram>
XML
printf 'od 1\nodm 3\notick 4\nof1 0\nof2 0\nopa 9\n' >"$dir/suffix.expect"

# The clashes blockc used to refuse, now renamed: a parameter named like
# a block's coefficient field (g_k), block 'a_b' beside block 'b' of
# subsystem 'a', an Inport t0 (the Inputs struct's time) and an Inport
# named like another's rate field (in, in_rate).
cat >"$dir/clash.xml" <<XML
<diagram name="clash">
  <solver method="rk4" step="0.1" stop="0.2"/>
  <param name="g_k" value="2"/>
  <block type="Constant" name="two" value="2"/>
  <block type="Constant" name="zero" value="0"/>
  <block type="Gain" name="g" k="g_k"/>
  <block type="Integrator" name="a_b" ic="5"/>
  <subsystem name="a">
    <block type="Constant" name="z" value="0"/>
    <block type="Integrator" name="b" ic="6"/>
    <block type="Outport" name="out"/>
    <line from="z" to="b"/>
    <line from="b" to="out"/>
  </subsystem>
  <block type="Inport" name="t0"/>
  <block type="Inport" name="in"/>
  <block type="Inport" name="in_rate"/>
  <block type="Sum" name="ins" signs="+++"/>
  <block type="Outport" name="og"/>
  <block type="Outport" name="oab"/>
  <block type="Outport" name="oa"/>
  <block type="Outport" name="oins"/>
  <line from="zero" to="a_b"/>
  <line from="two" to="g"/>
  <line from="t0" to="ins:1"/>
  <line from="in" to="ins:2"/>
  <line from="in_rate" to="ins:3"/>
  <line from="g" to="og"/>
  <line from="a_b" to="oab"/>
  <line from="a" to="oa"/>
  <line from="ins" to="oins"/>
</diagram>
XML
printf 'og 4\noab 5\noa 6\noins 0\n' >"$dir/clash.expect"

# A Constant -0 must stay -0: 1/u is then -inf.
cat >"$dir/negzero.xml" <<XML
<diagram name="negzero">
  <solver method="rk4" step="0.1" stop="0.2"/>
  <block type="Constant" name="one" value="1"/>
  <block type="Constant" name="nz" value="-0"/>
  <block type="Product" name="recip" ops="*/"/>
  <block type="Outport" name="inv"/>
  <line from="one" to="recip:1"/>
  <line from="nz" to="recip:2"/>
  <line from="recip" to="inv"/>
</diagram>
XML
printf 'inv -inf\n' >"$dir/negzero.expect"

# Names spelled like the identifiers blockc derives from others: an
# enabled subsystem a (EnablePort en: the flags a_en_on, a_en_rst, its
# memory a_en_m; Integrator x: state a_x, stage locals x_a_x_0, s2_a_x_0,
# k1_a_x_0; UnitDelay d: memory a_d_m, held output a_d_h), and beside it
# root Integrators named like each of those (states of their own: each
# reads itself through a Gain of 0, which keeps it out of lane groups).
grammar="a_en_on a_en_rst a_en_m a_en_h a_en_y a_x_h a_x_y a_x_m a_d_m a_d_h
a_d_y a_d_ic a_x_upper a_x_ic a_x_y_s1 a_x_y_s2 a_x_on a_x_on_s1 x_a_x_0
s2_a_x_0 k1_a_x_0 k6_a_x_0 a_x_rate a_u_y a_y_h lanes_a lanes_a_x
a_x_0 a_x_k hit1 x0 k1_0 s2_0 grammar_step grammar_derivs grammar_Params"
{
	echo '<diagram name="grammar">'
	echo '  <solver method="rk4" step="0.1" stop="0.2"/>'
	echo '  <block type="Constant" name="one" value="1"/>'
	echo '  <subsystem name="a">'
	echo '    <block type="Inport" name="u" port="1"/>'
	echo '    <block type="EnablePort" name="en" states="reset" outputs="reset"/>'
	echo '    <block type="Integrator" name="x" ic="0.5"/>'
	echo '    <block type="UnitDelay" name="d" ic="0.25" sample="0.1"/>'
	echo '    <block type="Outport" name="y" port="1"/>'
	echo '    <block type="Outport" name="yd" port="2"/>'
	echo '    <line from="u" to="x"/>'
	echo '    <line from="x" to="y"/>'
	echo '    <line from="u" to="d"/>'
	echo '    <line from="d" to="yd"/>'
	echo '  </subsystem>'
	echo '  <line from="one" to="a:1"/>'
	echo '  <line from="one" to="a:2"/>'
	echo '  <block type="Outport" name="ay"/>'
	echo '  <block type="Outport" name="ayd"/>'
	echo '  <line from="a:1" to="ay"/>'
	echo '  <line from="a:2" to="ayd"/>'
	k=0
	for w in $grammar; do
		k=$((k + 1))
		echo "  <block type=\"Integrator\" name=\"$w\" ic=\"$k\"/>"
		echo "  <block type=\"Gain\" name=\"g$k\" k=\"0\"/>"
		echo "  <block type=\"Outport\" name=\"o$k\"/>"
		echo "  <line from=\"$w\" to=\"g$k\"/>"
		echo "  <line from=\"g$k\" to=\"$w\"/>"
		echo "  <line from=\"$w\" to=\"o$k\"/>"
	done
	echo '</diagram>'
} >"$dir/grammar.xml"
{
	echo 'ay 0.5'
	echo 'ayd 0.25'
	k=0
	for w in $grammar; do
		k=$((k + 1))
		echo "o$k $k"
	done
} >"$dir/grammar.expect"
