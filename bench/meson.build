# The board benchmark: host rate beside the cycle model's rate (not a test).
board_bench = executable('board_bench', 'board_bench.c', 'table1.c',
  dependencies : [hwemu_dep, m_dep],
)

# PNG pictures of the §4 functions for a person to look at (not a test).
png_dep = dependency('libpng', required : false)
if png_dep.found()
  board_images = executable('board_images', 'board_images.c',
    dependencies : [hwemu_dep, m_dep, png_dep],
  )
endif
