# titanstat's per-request counts checked exactly (tests/stats/run).
executable('stats_client', 'stats_client.c',
  dependencies : [dependency('x11'), dependency('xrender')],
  install : false)
