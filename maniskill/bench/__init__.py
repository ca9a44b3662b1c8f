"""Benchmarks behind `msf bench`: figures measured on this machine, not asserted in tests."""
