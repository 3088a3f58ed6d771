#!/bin/sh
# gen_chains.sh N K - writes to stdout the diagram the MPI benchmark
# times on 1 and 2 ranks (bench/mpi/run.sh): two halves, a in partition 0
# and b in partition 1, each a chain of N fourth-order TransferFcn blocks
# driven by the sum of K Sine sources (distinct frequencies, so no two
# share a sin() call) and of the other half's last output.  Each chain
# block feeds the next through a state's output (no direct feedthrough),
# so each half is one rank's work and two signals cross per stage, in one
# exchange.  The sines make the compute per rank heavy while the source
# stays small enough for the C compiler.
n=${1:-100}
k=${2:-200}
awk -v n="$n" -v k="$k" 'BEGIN {
	print "<diagram name=\"mpi_chains\">"
	print "  <solver method=\"rk4\" step=\"0.001\" stop=\"1\"/>"
	print "  <param name=\"den\" value=\"[1 2.6 2.6 1.3 0.3]\"/>"
	print "  <param name=\"num\" value=\"[0.3]\"/>"
	signs = "+"
	for (i = 0; i < k; i++)
		signs = signs "+"
	for (c = 0; c < 2; c++) {
		ch = c ? "b" : "a"
		for (i = 1; i <= k; i++)
			printf "  <block type=\"Sine\" name=\"%s_w%d\" amplitude=\"%g\" frequency=\"%g\" partition=\"%d\"/>\n", ch, i, 1 / k, 1 + 0.01 * i + c * 0.005, c
		printf "  <block type=\"Sum\" name=\"%s_in\" signs=\"%s\" partition=\"%d\"/>\n", ch, signs, c
		for (i = 1; i <= n; i++)
			printf "  <block type=\"TransferFcn\" name=\"%s%d\" num=\"num\" den=\"den\" partition=\"%d\"/>\n", ch, i, c
		for (i = 1; i <= k; i++)
			printf "  <line from=\"%s_w%d\" to=\"%s_in:%d\"/>\n", ch, i, ch, i
		printf "  <line from=\"%s_in\" to=\"%s1\"/>\n", ch, ch
		for (i = 1; i < n; i++)
			printf "  <line from=\"%s%d\" to=\"%s%d\"/>\n", ch, i, ch, i + 1
	}
	printf "  <line from=\"b%d\" to=\"a_in:%d\"/>\n", n, k + 1
	printf "  <line from=\"a%d\" to=\"b_in:%d\"/>\n", n, k + 1
	print "  <block type=\"Outport\" name=\"a_out\"/>"
	print "  <block type=\"Outport\" name=\"b_out\"/>"
	printf "  <line from=\"a%d\" to=\"a_out\"/>\n", n
	printf "  <line from=\"b%d\" to=\"b_out\"/>\n", n
	print "</diagram>"
}'
