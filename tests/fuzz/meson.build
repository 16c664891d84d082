# The in-tree fuzzers and their helpers (issue 12); tests/fuzz/run-board
# and tests/fuzz/run-proto run them.
# fuzz_board: the board's packet parser and executor, fast vs reference
# path, plain random driver (any compiler); fuzz_board_libfuzzer: the same
# executor as a libFuzzer target, only when the compiler is clang.
fzb_src = ['fzb_run.c', 'fzb_packet.c']
fuzz_board_exe = executable('fuzz_board', 'fzb_main.c', fzb_src,
  dependencies : [hwemu_dep], install : false)
if cc.get_id() == 'clang'
  executable('fuzz_board_libfuzzer', 'fzb_libfuzzer.c', fzb_src,
    c_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'],
    dependencies : [hwemu_dep], install : false)
endif

# fuzz_proto: the X protocol fuzzer (raw sockets, both byte orders);
# extremes: issue 12's PolySegment / PolyArc cases on two servers.
fz_x11 = dependency('x11', required : false)
if fz_x11.found()
  executable('fuzz_proto', 'fzp_main.c', 'fzp_conn.c', 'fzp_core.c',
    'fzp_ext.c', 'fzb_packet.c', dependencies : [fz_x11, hwemu_dep],
    install : false)
  executable('extremes', 'extremes.c', dependencies : [fz_x11],
    install : false)
  # the soak test's clients (tests/soak/run), built here so that the
  # top-level meson.build needs only subdir('tests/fuzz')
  executable('soak_client', '../soak/soak_client.c',
    dependencies : [fz_x11], install : false)
endif
