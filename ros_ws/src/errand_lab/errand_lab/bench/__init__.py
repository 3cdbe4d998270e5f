"""The benchmarks' library: bench/*.py are scripts over it (arguments, the sweep, the table, the
plot).

- :mod:`.results`: where a run writes, its JSON and plot, its row files, the graph it starts;
- :mod:`.stats`: means with 95 % intervals over seeds, paired shares of a gap;
- :mod:`.sweep`: the delivery sweep every delivery benchmark runs: its settings, its arms (a
  name and a PolicySpec), one episode's row, the checkpoint of rows a run resumes from;
- :mod:`.tables`: the paired tables over a sweep's rows (each arm against manual and the oracle).
"""
