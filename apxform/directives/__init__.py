"""Active-perception directive passes: AST -> AST.

``rewrite(program, options)`` is the whole substitution; ``Options`` holds the
five options and the presets of approaches 1–5.
"""

from apxform.directives.options import InvalidOptions, Options, all_valid_options
from apxform.directives.rewrite import RewriteResult, rewrite

__all__ = ["InvalidOptions", "Options", "RewriteResult", "all_valid_options", "rewrite"]
