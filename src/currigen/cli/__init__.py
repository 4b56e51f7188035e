"""The ``currigen`` command line: one module per command group."""
