"""`python -m maniskill` runs the `msf` command line."""

from maniskill.cli.app import main

main()
