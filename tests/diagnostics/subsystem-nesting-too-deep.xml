<!-- Subsystems nested 65 deep, one more than the limit. -->
<diagram name="m">
<subsystem name="s0">
<subsystem name="s1">
<subsystem name="s2">
<subsystem name="s3">
<subsystem name="s4">
<subsystem name="s5">
<subsystem name="s6">
<subsystem name="s7">
<subsystem name="s8">
<subsystem name="s9">
<subsystem name="s10">
<subsystem name="s11">
<subsystem name="s12">
<subsystem name="s13">
<subsystem name="s14">
<subsystem name="s15">
<subsystem name="s16">
<subsystem name="s17">
<subsystem name="s18">
<subsystem name="s19">
<subsystem name="s20">
<subsystem name="s21">
<subsystem name="s22">
<subsystem name="s23">
<subsystem name="s24">
<subsystem name="s25">
<subsystem name="s26">
<subsystem name="s27">
<subsystem name="s28">
<subsystem name="s29">
<subsystem name="s30">
<subsystem name="s31">
<subsystem name="s32">
<subsystem name="s33">
<subsystem name="s34">
<subsystem name="s35">
<subsystem name="s36">
<subsystem name="s37">
<subsystem name="s38">
<subsystem name="s39">
<subsystem name="s40">
<subsystem name="s41">
<subsystem name="s42">
<subsystem name="s43">
<subsystem name="s44">
<subsystem name="s45">
<subsystem name="s46">
<subsystem name="s47">
<subsystem name="s48">
<subsystem name="s49">
<subsystem name="s50">
<subsystem name="s51">
<subsystem name="s52">
<subsystem name="s53">
<subsystem name="s54">
<subsystem name="s55">
<subsystem name="s56">
<subsystem name="s57">
<subsystem name="s58">
<subsystem name="s59">
<subsystem name="s60">
<subsystem name="s61">
<subsystem name="s62">
<subsystem name="s63">
<subsystem name="s64">
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</subsystem>
</diagram>
