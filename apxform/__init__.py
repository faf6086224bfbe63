"""apxform: active perception for Jason BDI agents, by syntactic substitution."""

__version__ = "0.1.0"
