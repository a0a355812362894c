# benchmarks: see Makefile 'bench'
