# machine.sh - sourced by the benchmarks: one line naming the CPU, its
# cores and its widest vectors, for comparing runs across machines (the
# multiscale rows run about twice as fast, against the same gdaldem time,
# on an AVX-512 machine as on an AVX2-only one).  Where the model name is
# generic ("AMD EPYC"), the CPU family and model say which generation.
# The cores are those this process may use, whatever OMP_NUM_THREADS
# (which nproc would otherwise report).
bench_machine() {
	local model family number isa=baseline
	model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -1)
	family=$(sed -n 's/^cpu family[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -1)
	number=$(sed -n 's/^model[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -1)
	[ -n "$family" ] && [ -n "$number" ] && model="${model:-unknown} (family $family, model $number)"
	grep -qw avx2 /proc/cpuinfo 2>/dev/null && isa=AVX2
	grep -qw avx512f /proc/cpuinfo 2>/dev/null && isa=AVX-512
	echo "cpu: ${model:-unknown}, $(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc) cores, widest vectors $isa"
}
bench_machine
