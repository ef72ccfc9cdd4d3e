"""Subcommands of the ``eyels`` CLI, one module each."""
