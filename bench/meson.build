# The board benchmark: host rate beside the cycle model's rate (not a test).
board_bench = executable('board_bench', 'board_bench.c', 'table1.c',
  dependencies : [hwemu_dep, m_dep],
)
