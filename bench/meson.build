# the board benchmark (bench/board_bench.c) comes in the next commit
