"""HTML pages with inline SVG: a run's ``report.html`` (:mod:`.plan_page`), a benchmark run's
(:mod:`.bench_page`), and the action graph (:mod:`.graph_picture`); drawing helpers in :mod:`.svg`."""
