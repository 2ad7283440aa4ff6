# machine.sh - sourced by the benchmarks: one line naming the CPU, its
# cores and its widest vectors, for comparing runs across machines (the
# multiscale rows ran about twice as fast, against the same gdaldem time,
# on an AVX-512 machine as on an AVX2-only one).
bench_machine() {
	local model isa=baseline
	model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -1)
	grep -qw avx2 /proc/cpuinfo 2>/dev/null && isa=AVX2
	grep -qw avx512f /proc/cpuinfo 2>/dev/null && isa=AVX-512
	echo "cpu: ${model:-unknown}, $(nproc) cores, widest vectors $isa"
}
bench_machine
