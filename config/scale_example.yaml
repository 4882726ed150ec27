# The scale example (README, "Outgrowing one machine"): the alpha-beta map of the breakage point on the
# event-driven route, 317 x 317 = 100 489 points in 8 chunks, i.e. 8 cluster jobs of 12 562 points and
# one merge.  Not part of the default build: `--configfile config/scale_example.yaml` adds this study to
# those of config/config.yaml; `python workflow/slurm/scale_example.py` runs it serially and through SLURM
# and writes results/benchmarks/studies/scale_example.json.  For a 10^6-point map: 1000 x 1000 points
# and chunks: 80 keep each job at the same size.
studies:
  scale_events_map:
    base: fig5
    vary: {alpha: {lin: [1.5, 10.0, 317]}, beta: {log: [0.5, 5.0, 317]}}
    route: events
    chunks: 8
