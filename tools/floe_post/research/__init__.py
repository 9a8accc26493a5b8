"""Research tools: one command line each (main(argv)), run as tools/research.py NAME [ARGS]."""
