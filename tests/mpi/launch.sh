# launch.sh - sourced by the MPI tests: `launch N ARGS...` runs ARGS on N
# ranks with the mpirun on PATH.  Open MPI refuses to run as root (CI does)
# unless told it may, and more ranks than cores unless oversubscribed.
OMPI_ALLOW_RUN_AS_ROOT=1
OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM
export OMPI_MCA_rmaps_base_oversubscribe
mpi_extra=
if mpirun --version 2>&1 | grep -q "Open MPI"; then
	mpi_extra=--oversubscribe
fi

# Under scripts/sanitize.sh the ranks look for no leaks: Open MPI keeps
# memory to the end on purpose and unloads its plugins at MPI_Finalize,
# so LeakSanitizer would report allocations of "<unknown module>" (a
# later detect_leaks overrides an earlier one); invalid accesses and
# undefined behaviour still fail the test.
launch() {
	n=$1
	shift
	# shellcheck disable=SC2086 # mpi_extra is empty or one word
	ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
		timeout 120 mpirun $mpi_extra -np "$n" "$@"
}
