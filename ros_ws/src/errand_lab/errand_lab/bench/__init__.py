"""The benchmarks' library: bench/*.py are scripts over it (arguments, the sweep, the table, the
plot); their statistics over seeds are errand_lab.stats'.

- :mod:`.results`: where a run writes, its JSON and plot, its row files, the graph it starts;
- :mod:`.sweep`: the delivery sweep every delivery benchmark runs: its settings, its arms (a
  name and a PolicySpec), one episode's row, the checkpoint of rows a run resumes from;
- :mod:`.tables`: the paired tables over a sweep's rows (each arm against manual and the oracle).
"""
