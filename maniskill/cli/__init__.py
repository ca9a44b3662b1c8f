"""The `msf` command line: the only place that prints and exits."""
