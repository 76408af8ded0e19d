"""Benchmarks that print numbers: ``labkit bench NAME`` runs ``labkit/bench/NAME.py``."""
