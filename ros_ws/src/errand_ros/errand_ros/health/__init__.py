"""Health on /diagnostics (diagnostics: ``Health`` and its pieces; node_reports: what each node
reports) and ``errand doctor`` (doctor), which reads it.
"""
