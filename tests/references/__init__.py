"""The reference oracles: independent methods that the tests and the engine benchmark compare
against (tests/README.md)."""
