#!/bin/sh
# regenerate.sh [BLOCKC] - rewrites generated/ from diagrams/ with blockc
# (default: build/blockc/blockc).  Review the diff before committing it.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
blockc=${1:-$root/build/blockc/blockc}
for d in "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml "$root"/diagrams/f16/*.xml; do
	rel=${d#"$root"/diagrams/}
	name=${rel%.xml}   # nasa/atmos_01 for diagrams/nasa/atmos_01.xml
	mkdir -p "$root/generated/$name"
	# a diagram that marks partitions gets its MPI file too
	target=c
	grep -q 'partition="' "$d" && target=mpi
	"$blockc" -q --target $target "$d" -o "$root/generated/$name"
	# and the batch files, for review beside the model they include
	"$blockc" --target batch "$d" -o "$root/generated/$name"
	"$blockc" --target cuda "$d" -o "$root/generated/$name"
done
